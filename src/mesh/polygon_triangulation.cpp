// Ear clipping (see polygon_triangulation.h): the polygon is laid flat in the
// plane of its Newell normal and an ear (a convex corner with no other corner
// in its triangle) is cut off at a time.
#include "mesh/polygon_triangulation.h"

#include <cmath>

#include "core/limits.h"

namespace platefit {

namespace {

float cross2(glm::vec2 a, glm::vec2 b) { return a.x * b.y - a.y * b.x; }

bool insideOrOn(glm::vec2 p, glm::vec2 a, glm::vec2 b, glm::vec2 c)
{
    return cross2(b - a, p - a) >= 0.0f && cross2(c - b, p - b) >= 0.0f && cross2(a - c, p - c) >= 0.0f;
}

} // namespace

bool triangulatePolygon(const std::vector<glm::vec3>& positions, std::span<const std::uint32_t> corners,
                        std::vector<glm::uvec3>& out)
{
    const std::size_t n = corners.size();
    auto fan = [&](std::span<const std::uint32_t> ring) {
        for (std::size_t i = 1; i + 1 < ring.size(); ++i) {
            out.push_back({ring[0], ring[i], ring[i + 1]});
        }
    };
    const glm::vec3 origin = positions[corners[0]];
    glm::vec3 normal(0.0f); // Newell's normal: robust for non-planar polygons
    for (std::size_t i = 0; i < n; ++i) {
        normal += glm::cross(positions[corners[i]] - origin, positions[corners[(i + 1) % n]] - origin);
    }
    const float length = glm::length(normal);
    if (n == 3 || !(length > 0.0f) || !std::isfinite(length)) {
        fan(corners); // a triangle, or a degenerate polygon that the clean-up removes anyway
        return n == 3;
    }
    normal /= length;
    const glm::vec3 u = glm::normalize(std::abs(normal.x) < 0.9f ? glm::cross(normal, glm::vec3(1, 0, 0))
                                                                 : glm::cross(normal, glm::vec3(0, 1, 0)));
    const glm::vec3 v = glm::cross(normal, u); // (u, v, normal) right-handed: the face is counter-clockwise
    std::vector<glm::vec2> flat(n);
    for (std::size_t i = 0; i < n; ++i) {
        const glm::vec3 d = positions[corners[i]] - origin;
        flat[i] = {glm::dot(d, u), glm::dot(d, v)};
    }
    std::vector<std::size_t> ring(n);
    for (std::size_t i = 0; i < n; ++i) {
        ring[i] = i;
    }
    std::uint64_t work = 0; // point-in-triangle tests, against limits::kEarClippingBudget
    while (ring.size() > 3 && work < limits::kEarClippingBudget) {
        const std::size_t m = ring.size();
        bool clipped = false;
        for (std::size_t i = 0; i < m && !clipped; ++i) {
            const std::size_t a = ring[(i + m - 1) % m], b = ring[i], c = ring[(i + 1) % m];
            if (cross2(flat[b] - flat[a], flat[c] - flat[b]) <= 0.0f) {
                continue; // reflex or straight corner: not an ear
            }
            bool empty = true;
            work += m;
            for (std::size_t j : ring) {
                if (j != a && j != b && j != c && insideOrOn(flat[j], flat[a], flat[b], flat[c])) {
                    empty = false;
                    break;
                }
            }
            if (empty) {
                out.push_back({corners[a], corners[b], corners[c]});
                ring.erase(ring.begin() + static_cast<std::ptrdiff_t>(i));
                clipped = true;
            }
        }
        if (!clipped) {
            break; // self-intersecting: no ear left, fan the rest (as past the work budget)
        }
    }
    std::vector<std::uint32_t> rest;
    for (std::size_t i : ring) {
        rest.push_back(corners[i]);
    }
    fan(rest);
    return ring.size() == 3;
}

} // namespace platefit
