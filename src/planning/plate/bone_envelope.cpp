// Resting across the path: at every kStationSpacing of the path, rays down the
// section normal from kHighestRise above points to either side (all cast at
// once) give the bone's profile across; a flat plate pressed down at its
// middle rests on the profile's upper hull there. Between stations the rest is
// interpolated.
#include "planning/plate/detail/bone_envelope.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace platefit {

namespace {

// The rest is looked at this often along the path: a ring is 5 mm across.
constexpr float kStationSpacing = 1.0f; // mm
// Where across the profile is looked at, as fractions of the half-width.
constexpr std::array<float, 5> kAcross = {-1.0f, -0.5f, 0.0f, 0.5f, 1.0f};
// Bone this much over the path point itself: the point is in a crevice (a
// groove's floor, a corner), which the closing lies across, not a plate's rest.
constexpr float kOverPath = 0.05f; // mm
// A look goes on from a wall it crossed this far past it.
constexpr float kStepPast = 1e-3f; // mm
// Lines whose heights at the middle differ by less than this rest alike.
constexpr float kSameHeight = 1e-4f; // mm

// The rest of a flat plate centred over x = 0 on the profile points (x, height;
// the middle one the path's own):
// the least height at 0 of a line no point rises above. When several lines
// reach it (the middle point itself holds the plate), the one nearest level.
RestAcross restOn(const std::array<glm::vec2, kAcross.size()>& profile)
{
    float lowest = std::numeric_limits<float>::max(), leastSlope = 0.0f, mostSlope = 0.0f;
    // Such a line rests on a point at or left of the middle and one at or right of it.
    for (const glm::vec2& a : profile) {
        for (const glm::vec2& b : profile) {
            if (!(a.x <= 0.0f && b.x >= 0.0f && b.x > a.x)) {
                continue;
            }
            const float slope = (b.y - a.y) / (b.x - a.x);
            float raise = 0.0f;
            for (const glm::vec2& p : profile) {
                raise = std::max(raise, p.y - (a.y + slope * (p.x - a.x)));
            }
            const float height = a.y - slope * a.x + raise;
            if (height < lowest - kSameHeight) {
                lowest = height;
                leastSlope = mostSlope = slope;
            } else if (height <= lowest + kSameHeight) {
                leastSlope = std::min(leastSlope, slope);
                mostSlope = std::max(mostSlope, slope);
            }
        }
    }
    // Rising toward +lateral, the plate turns its normal toward -lateral: a negative turn about the tangent.
    return {lowest, -std::atan(std::clamp(0.0f, leastSlope, mostSlope))};
}

// The bone's height over the path level along one look down from kHighestRise:
// none there is far below. A look that starts inside the bone and leaves it
// above the path level has crossed another wall (of a groove narrower than the
// look is high) and looks on; one that leaves it below started inside a wall
// beside the path, which rises at least as high as the look started.
float heightAcross(const Surface& surface, const Ray& ray, std::optional<SurfaceHit> hit)
{
    float travelled = 0.0f;
    while (hit && glm::dot(hit->normal, ray.direction) > 0.0f) {
        travelled += hit->distance;
        if (travelled >= kHighestRise) {
            return kHighestRise;
        }
        hit = surface.pick(
            {ray.origin + travelled * ray.direction, ray.direction, kStepPast, ray.tFar - travelled});
    }
    return hit ? kHighestRise - (travelled + hit->distance) : -kHighestRise;
}

} // namespace

std::vector<RestAcross> restAcross(const Surface& surface, const DevelopedCurve& path, float halfWidth)
{
    const std::size_t n = path.p.size();
    std::vector<RestAcross> rest(n);
    if (n < 2 || !(halfWidth > 0.0f)) {
        return rest;
    }
    // Stations: the first point, then one every kStationSpacing of arc, and the last.
    std::vector<std::size_t> stations{0};
    float along = 0.0f;
    for (std::size_t j = 1; j < n; ++j) {
        along += glm::distance(path.p[j - 1], path.p[j]);
        if (along >= kStationSpacing || j + 1 == n) {
            stations.push_back(j);
            along = 0.0f;
        }
    }
    std::vector<Ray> rays;
    rays.reserve(stations.size() * kAcross.size());
    for (const std::size_t j : stations) {
        const glm::vec3 lateral = glm::cross(path.t[j], path.m[j]);
        for (const float across : kAcross) {
            const glm::vec3 from = path.p[j] + across * halfWidth * lateral + kHighestRise * path.m[j];
            rays.push_back({from, -path.m[j], 0.0f, kHighestRise + kHighestRise});
        }
    }
    std::vector<std::optional<SurfaceHit>> hits(rays.size());
    surface.pickMany(rays, hits);
    std::vector<RestAcross> atStation(stations.size());
    for (std::size_t k = 0; k < stations.size(); ++k) {
        std::array<glm::vec2, kAcross.size()> profile{};
        for (std::size_t a = 0; a < kAcross.size(); ++a) {
            const std::size_t r = k * kAcross.size() + a;
            profile[a] = {kAcross[a] * halfWidth, heightAcross(surface, rays[r], hits[r])};
        }
        // The path is the bone under the plate there (over a gap, the span's straight line).
        glm::vec2& onPath = profile[kAcross.size() / 2];
        const bool inCrevice = onPath.y > kOverPath;
        onPath.y = 0.0f;
        atStation[k] = inCrevice ? RestAcross{} : restOn(profile);
    }
    for (std::size_t k = 0; k + 1 < stations.size(); ++k) {
        const std::size_t a = stations[k], b = stations[k + 1];
        for (std::size_t j = a; j <= b; ++j) {
            const float u = b > a ? float(j - a) / float(b - a) : 0.0f;
            rest[j] = {(1.0f - u) * atStation[k].rise + u * atStation[k + 1].rise,
                       (1.0f - u) * atStation[k].tilt + u * atStation[k + 1].tilt};
        }
    }
    return rest;
}

} // namespace platefit
