// The fragment handle's geometry (see fragment_handle.h).
#include "app/window/detail/fragment_handle.h"

#include <algorithm>
#include <cmath>
#include <optional>

namespace platefit {

namespace {

constexpr float kRingMarginMm = 2.0f;  // between the fragment's farthest point and its rings
constexpr double kEdgeOnCosine = 0.08; // a ray this near its ring's plane (about 4.6 deg) turns nothing

// Where the ray through the pixel meets the plane through `point` with unit
// `normal`; none when it runs (nearly) along it or meets it behind the eye.
std::optional<glm::dvec3> onPlane(const Camera& camera, glm::ivec2 viewSize, glm::vec2 pixel,
                                  const glm::dvec3& point, const glm::dvec3& normal, double minCosine)
{
    const Ray ray = camera.rayThroughPixel(pixel, viewSize);
    const glm::dvec3 direction = glm::normalize(glm::dvec3(ray.direction));
    const double along = glm::dot(direction, normal);
    if (std::abs(along) < minCosine) {
        return std::nullopt;
    }
    const double t = glm::dot(point - glm::dvec3(ray.origin), normal) / along;
    if (t <= 0.0) {
        return std::nullopt;
    }
    return glm::dvec3(ray.origin) + t * direction;
}

// The distance from p to the segment ab, in pixels.
float segmentDistance(glm::vec2 p, glm::vec2 a, glm::vec2 b)
{
    const glm::vec2 ab = b - a;
    const float length2 = glm::dot(ab, ab);
    const float t = length2 > 0.0f ? std::clamp(glm::dot(p - a, ab) / length2, 0.0f, 1.0f) : 0.0f;
    return glm::length(p - (a + t * ab));
}

} // namespace

std::vector<HandleRing> handleRings(const glm::vec3& centre, float reach)
{
    const float radius = reach + kRingMarginMm;
    return {{centre, {1, 0, 0}, radius}, {centre, {0, 1, 0}, radius}, {centre, {0, 0, 1}, radius}};
}

int ringUnder(const std::vector<HandleRing>& rings, const Camera& camera, glm::ivec2 viewSize,
              glm::vec2 pixel, float reach)
{
    int found = -1;
    float best = reach;
    for (std::size_t r = 0; r < rings.size(); ++r) {
        const std::vector<glm::vec3> points = ringPoints(rings[r]);
        for (std::size_t i = 0; i < points.size(); ++i) {
            const glm::vec3 a = camera.project(points[i], viewSize);
            const glm::vec3 b = camera.project(points[(i + 1) % points.size()], viewSize);
            if (a.z < 0.0f || a.z > 1.0f || b.z < 0.0f || b.z > 1.0f) {
                continue; // behind the eye or beyond the far plane
            }
            const float d = segmentDistance(pixel, glm::vec2(a), glm::vec2(b));
            if (d < best) {
                best = d;
                found = static_cast<int>(r);
            }
        }
    }
    return found;
}

glm::dvec3 viewPlaneShift(const Camera& camera, glm::ivec2 viewSize, const glm::vec3& pivot, glm::vec2 from,
                          glm::vec2 to)
{
    // The camera looks straight at the plane through the pivot: no ray runs along it.
    const glm::dvec3 normal = glm::dvec3(camera.forward());
    const auto a = onPlane(camera, viewSize, from, glm::dvec3(pivot), normal, 0.0);
    const auto b = onPlane(camera, viewSize, to, glm::dvec3(pivot), normal, 0.0);
    return a && b ? *b - *a : glm::dvec3(0.0);
}

RigidMotion ringTurn(const Camera& camera, glm::ivec2 viewSize, const HandleRing& ring, glm::vec2 from,
                     glm::vec2 to)
{
    const glm::dvec3 centre(ring.centre);
    const glm::dvec3 axis = glm::normalize(glm::dvec3(ring.axis));
    const auto a = onPlane(camera, viewSize, from, centre, axis, kEdgeOnCosine);
    const auto b = onPlane(camera, viewSize, to, centre, axis, kEdgeOnCosine);
    if (!a || !b || glm::length(*a - centre) < 1e-6 || glm::length(*b - centre) < 1e-6) {
        return {};
    }
    const glm::dvec3 u = glm::normalize(*a - centre);
    const glm::dvec3 v = glm::normalize(*b - centre);
    const double degrees = glm::degrees(std::atan2(glm::dot(glm::cross(u, v), axis), glm::dot(u, v)));
    RigidMotion turn;
    turn.rotation = rotationAbout(axis, degrees);
    turn.translation = centre - turn.rotation * centre;
    return turn;
}

} // namespace platefit
