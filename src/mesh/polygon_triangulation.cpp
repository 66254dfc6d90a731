// Ear clipping (see polygon_triangulation.h): the polygon is laid flat in the
// plane of its Newell normal and an ear (a convex corner with no other corner
// in its triangle) is cut off at a time. Holes are first joined to the
// outline by cuts, as David Eberly describes in "Triangulation by Ear
// Clipping": from a hole's corner farthest along u, a ray along u meets the
// outline; the corner there that the hole's corner sees is joined to it.
#include "mesh/polygon_triangulation.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <utility>

#include "core/limits.h"

namespace platefit {

namespace {

float cross2(glm::vec2 a, glm::vec2 b) { return a.x * b.y - a.y * b.x; }

// An ear whose corner turns by less than this (the sine of its angle) is flat.
constexpr float kFlatEar = 1e-4f;

bool insideOrOn(glm::vec2 p, glm::vec2 a, glm::vec2 b, glm::vec2 c)
{
    return cross2(b - a, p - a) >= 0.0f && cross2(c - b, p - b) >= 0.0f && cross2(a - c, p - c) >= 0.0f;
}

// The plane a polygon is laid flat in: (u, v, its Newell normal) right-handed,
// so a polygon running counter-clockwise about that normal runs
// counter-clockwise in (u, v).
struct PlaneFrame {
    glm::vec3 origin{0.0f};
    glm::vec3 u{1.0f, 0.0f, 0.0f};
    glm::vec3 v{0.0f, 1.0f, 0.0f};

    glm::vec2 flat(const glm::vec3& p) const { return {glm::dot(p - origin, u), glm::dot(p - origin, v)}; }
};

// Empty for a polygon of no area (or not finite).
std::optional<PlaneFrame> planeFrame(const std::vector<glm::vec3>& positions,
                                     std::span<const std::uint32_t> corners)
{
    const std::size_t n = corners.size();
    const glm::vec3 origin = positions[corners[0]];
    glm::vec3 normal(0.0f); // Newell's normal: robust for non-planar polygons
    for (std::size_t i = 0; i < n; ++i) {
        normal += glm::cross(positions[corners[i]] - origin, positions[corners[(i + 1) % n]] - origin);
    }
    const float length = glm::length(normal);
    if (!(length > 0.0f) || !std::isfinite(length)) {
        return std::nullopt;
    }
    normal /= length;
    const glm::vec3 u = glm::normalize(std::abs(normal.x) < 0.9f ? glm::cross(normal, glm::vec3(1, 0, 0))
                                                                 : glm::cross(normal, glm::vec3(0, 1, 0)));
    return PlaneFrame{origin, u, glm::cross(normal, u)};
}

// Whether segments a-b and c-d cross at a point inside both.
bool segmentsCross(glm::vec2 a, glm::vec2 b, glm::vec2 c, glm::vec2 d)
{
    const float abc = cross2(b - a, c - a), abd = cross2(b - a, d - a);
    const float cda = cross2(d - c, a - c), cdb = cross2(d - c, b - c);
    return ((abc > 0.0f && abd < 0.0f) || (abc < 0.0f && abd > 0.0f)) &&
           ((cda > 0.0f && cdb < 0.0f) || (cda < 0.0f && cdb > 0.0f));
}

// One polygon (counter-clockwise in flat coordinates) that holes are cut into.
class JoinedPolygon {
public:
    JoinedPolygon(std::span<const std::uint32_t> outline, const std::vector<glm::vec2>& flat)
        : m_corners(outline.begin(), outline.end()), m_flat(flat)
    {
    }

    const std::vector<std::uint32_t>& corners() const { return m_corners; }

    // Cuts the hole in; false when it is not inside the polygon.
    bool join(const std::vector<std::uint32_t>& hole)
    {
        if (!insideWithoutCrossing(hole)) {
            return false;
        }
        const auto farthest =
            std::max_element(hole.begin(), hole.end(),
                             [&](std::uint32_t a, std::uint32_t b) { return m_flat[a].x < m_flat[b].x; });
        const std::size_t start = std::size_t(farthest - hole.begin());
        const std::size_t k = seenCorner(m_flat[*farthest]);
        std::vector<std::uint32_t> joined(m_corners.begin(), m_corners.begin() + std::ptrdiff_t(k) + 1);
        for (std::size_t i = 0; i <= hole.size(); ++i) {
            joined.push_back(hole[(start + i) % hole.size()]);
        }
        joined.insert(joined.end(), m_corners.begin() + std::ptrdiff_t(k), m_corners.end());
        m_corners = std::move(joined);
        return true;
    }

private:
    glm::vec2 at(std::size_t k) const { return m_flat[m_corners[k % m_corners.size()]]; }

    bool reflex(std::size_t k) const
    {
        const std::size_t n = m_corners.size();
        return cross2(at(k) - at(k + n - 1), at(k + 1) - at(k)) <= 0.0f;
    }

    // Every corner of the hole inside (an odd number of edges to its right)
    // and no edge of the hole across an edge of the polygon.
    bool insideWithoutCrossing(const std::vector<std::uint32_t>& hole) const
    {
        const std::size_t n = m_corners.size();
        for (std::size_t i = 0; i < hole.size(); ++i) {
            const glm::vec2 p = m_flat[hole[i]], q = m_flat[hole[(i + 1) % hole.size()]];
            bool inside = false;
            for (std::size_t k = 0; k < n; ++k) {
                const glm::vec2 a = at(k), b = at(k + 1);
                if (segmentsCross(p, q, a, b)) {
                    return false;
                }
                if ((a.y > p.y) != (b.y > p.y) && a.x + (p.y - a.y) * (b.x - a.x) / (b.y - a.y) > p.x) {
                    inside = !inside;
                }
            }
            if (!inside) {
                return false;
            }
        }
        return true;
    }

    // The corner (its place in m_corners) that m, inside, sees along +u or
    // nearest to that direction.
    std::size_t seenCorner(glm::vec2 m) const
    {
        const std::size_t n = m_corners.size();
        float nearest = std::numeric_limits<float>::infinity();
        std::size_t edge = 0;
        for (std::size_t k = 0; k < n; ++k) {
            const glm::vec2 a = at(k), b = at(k + 1);
            if ((a.y > m.y) != (b.y > m.y)) {
                const float x = a.x + (m.y - a.y) * (b.x - a.x) / (b.y - a.y);
                if (x >= m.x && x < nearest) {
                    nearest = x;
                    edge = k;
                }
            }
        }
        const glm::vec2 hit(nearest, m.y);
        if (at(edge) == hit || at(edge + 1) == hit) {
            return atCopySeenFrom(at(edge) == hit ? edge : (edge + 1) % n, m);
        }
        std::size_t seen = at(edge).x > at(edge + 1).x ? edge : (edge + 1) % n;
        // A reflex corner inside the triangle from m along the ray to the
        // edge's end may hide that end; the one nearest the ray's direction does not.
        const glm::vec2 end = at(seen);
        float bestCosine = -2.0f, bestDistance = 0.0f;
        for (std::size_t k = 0; k < n; ++k) {
            const glm::vec2 p = at(k);
            const float sign = cross2(hit - m, end - m) > 0.0f ? 1.0f : -1.0f;
            const bool inTriangle = sign * cross2(hit - m, p - m) > 0.0f &&
                                    sign * cross2(end - hit, p - hit) > 0.0f &&
                                    sign * cross2(m - end, p - end) > 0.0f;
            if (m_corners[k] == m_corners[seen] || !inTriangle || !reflex(k)) {
                continue;
            }
            const float distance = glm::length(p - m);
            const float cosine = (p.x - m.x) / distance;
            if (cosine > bestCosine || (cosine == bestCosine && distance < bestDistance)) {
                bestCosine = cosine;
                bestDistance = distance;
                seen = k;
            }
        }
        return atCopySeenFrom(seen, m);
    }

    // A corner met twice (the end of an earlier cut): the copy whose inside
    // angle m lies in.
    std::size_t atCopySeenFrom(std::size_t k, glm::vec2 m) const
    {
        const std::size_t n = m_corners.size();
        for (std::size_t q = 0; q < n; ++q) {
            if (m_corners[q] != m_corners[k]) {
                continue;
            }
            const glm::vec2 before = at(q + n - 1), p = at(q), after = at(q + 1);
            const bool leftOfIn = cross2(p - before, m - before) > 0.0f;
            const bool leftOfOut = cross2(after - p, m - p) > 0.0f;
            if (cross2(p - before, after - p) > 0.0f ? leftOfIn && leftOfOut : leftOfIn || leftOfOut) {
                return q;
            }
        }
        return k;
    }

    std::vector<std::uint32_t> m_corners;
    const std::vector<glm::vec2>& m_flat; // by index into positions
};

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
    const auto frame = n == 3 ? std::nullopt : planeFrame(positions, corners);
    if (!frame) {
        fan(corners); // a triangle, or a degenerate polygon that the clean-up removes anyway
        return n == 3;
    }
    std::vector<glm::vec2> flat(n);
    for (std::size_t i = 0; i < n; ++i) {
        flat[i] = frame->flat(positions[corners[i]]);
    }
    std::vector<std::size_t> ring(n);
    for (std::size_t i = 0; i < n; ++i) {
        ring[i] = i;
    }
    std::uint64_t work = 0; // point-in-triangle tests, against limits::kEarClippingBudget
    while (ring.size() > 3 && work < limits::kEarClippingBudget) {
        const std::size_t m = ring.size();
        bool clipped = false;
        // An ear of (nearly) no area is cut only when no other is left: a
        // corner in a straight run (the sides of a label's strokes in a row)
        // goes with a neighbour instead, so no triangle is a needle a reader
        // would drop.
        for (std::size_t i = 0; i < 2 * m && !clipped; ++i) {
            const bool flatAllowed = i >= m;
            const std::size_t a = ring[(i + m - 1) % m], b = ring[i % m], c = ring[(i + 1) % m];
            const float turn = cross2(flat[b] - flat[a], flat[c] - flat[b]);
            if (turn <= 0.0f) {
                continue; // reflex or straight corner: not an ear
            }
            if (!flatAllowed &&
                turn <= kFlatEar * glm::length(flat[b] - flat[a]) * glm::length(flat[c] - flat[b])) {
                continue;
            }
            bool empty = true;
            work += m;
            for (std::size_t j : ring) {
                const std::uint32_t corner = corners[j]; // a corner met twice is the ear's own
                if (corner != corners[a] && corner != corners[b] && corner != corners[c] &&
                    insideOrOn(flat[j], flat[a], flat[b], flat[c])) {
                    empty = false;
                    break;
                }
            }
            if (empty) {
                out.push_back({corners[a], corners[b], corners[c]});
                ring.erase(ring.begin() + static_cast<std::ptrdiff_t>(i % m));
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

PolygonWithHolesSplit triangulatePolygonWithHoles(const std::vector<glm::vec3>& positions,
                                                  std::span<const std::uint32_t> outline,
                                                  const std::vector<std::vector<std::uint32_t>>& holes,
                                                  std::vector<glm::uvec3>& out)
{
    if (holes.empty()) {
        return {triangulatePolygon(positions, outline, out), std::nullopt};
    }
    const auto frame = planeFrame(positions, outline);
    if (!frame) {
        return {false, 0}; // an outline of no area has nothing inside it
    }
    std::vector<glm::vec2> flat(positions.size()); // by index into positions
    for (std::uint32_t i : outline) {
        flat[i] = frame->flat(positions[i]);
    }
    std::vector<std::pair<float, std::size_t>> order; // the holes, farthest along u first
    for (std::size_t h = 0; h < holes.size(); ++h) {
        float farthest = -std::numeric_limits<float>::infinity();
        for (std::uint32_t i : holes[h]) {
            flat[i] = frame->flat(positions[i]);
            farthest = std::max(farthest, flat[i].x);
        }
        order.emplace_back(-farthest, h);
    }
    std::sort(order.begin(), order.end());
    JoinedPolygon polygon(outline, flat);
    for (const auto& [ignored, h] : order) {
        if (holes[h].size() < 3 || !polygon.join(holes[h])) {
            return {false, h};
        }
    }
    return {triangulatePolygon(positions, polygon.corners(), out), std::nullopt};
}

} // namespace platefit
