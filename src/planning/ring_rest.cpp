// Resting a ring on the bone: rays along the ring's normal through its
// footprint find the bone under each point; the highest one is where the
// underside comes to lie. Rays start high enough to clear any bone over the
// footprint (a wall beside the path): one that starts inside the bone starts
// again higher.
#include "planning/ring_rest.h"

#include <algorithm>
#include <cmath>

namespace platefit {

namespace {

// Resting looks from this far above the centreline first: bone beside the path
// (a ridge the plate runs along) may rise this much under a ring's edge.
constexpr float kRestAbove = 3.0f;
// Bone is looked for from up to this far above a point when nearer is inside it.
constexpr float kLookHighest = 24.0f;
// A ring sinks at most this far below the centreline: bone deeper under its
// footprint (the floor of a wide groove, a gap) is not where the bars hold it.
constexpr float kRestBelow = 1.0f;
// Points on each circle inside the outline: between the hole and the rim, and
// inside the hole.
constexpr int kInnerCirclePoints = 24;

} // namespace

RingPose ringPose(const CentrelinePoint& at, const glm::vec3& forward)
{
    RingPose pose;
    pose.center = at.p;
    pose.normal = at.n;
    pose.forward = glm::normalize(forward - glm::dot(forward, at.n) * at.n);
    const glm::quat alignNormal(glm::vec3(0.0f, 1.0f, 0.0f), pose.normal);
    const glm::vec3 z = alignNormal * glm::vec3(0.0f, 0.0f, 1.0f);
    const float angle =
        std::atan2(glm::dot(glm::cross(z, pose.forward), pose.normal), glm::dot(z, pose.forward));
    pose.rotation = glm::angleAxis(angle, pose.normal) * alignNormal;
    return pose;
}

std::vector<glm::vec3> footprintPoints(const RingElement& element, const PlateSpec& plate)
{
    std::vector<glm::vec3> points;
    for (const glm::vec3& p : element.mesh.positions) {
        if (std::abs(p.y) < 1e-5f) {
            points.push_back(p);
        }
    }
    // The hole counts: bone rising into it would hold the ring up at the screw's head.
    points.push_back(glm::vec3(0.0f));
    for (const float radius :
         {0.25f * plate.holeDiameter, 0.25f * (plate.holeDiameter + plate.ringOuterDiameter)}) {
        for (int k = 0; k < kInnerCirclePoints; ++k) {
            const float angle = 6.2831853f * (float(k) + 0.5f) / float(kInnerCirclePoints);
            points.push_back({radius * std::cos(angle), 0.0f, radius * std::sin(angle)});
        }
    }
    return points;
}

namespace {

Ray riseRay(const glm::vec3& point, const glm::vec3& up, float above, float below)
{
    return {point + above * up, -up, 0.0f, above + below};
}

// The rise a first look from `above` found (hit), looked at again from twice
// as high while the look started inside the bone (it struck the bone's far
// side first). Inside the bone as high as kLookHighest, the bone rises at
// least to where the last look started.
std::optional<float> riseSeen(const Surface& surface, const glm::vec3& point, const glm::vec3& up,
                              float above, float below, std::optional<SurfaceHit> hit)
{
    while (hit && glm::dot(hit->normal, up) < 0.0f) {
        if (2.0f * above > kLookHighest) {
            return above;
        }
        above *= 2.0f;
        hit = surface.pick(riseRay(point, up, above, below));
    }
    if (!hit) {
        return std::nullopt;
    }
    return above - hit->distance;
}

} // namespace

std::optional<float> boneRise(const Surface& surface, const glm::vec3& point, const glm::vec3& up,
                              float above, float below)
{
    return riseSeen(surface, point, up, above, below, surface.pick(riseRay(point, up, above, below)));
}

RingPose restOnBone(const Surface& surface, const PlateSpec& plate, const std::vector<glm::vec3>& footprint,
                    RingPose pose)
{
    const float above = kRestAbove + plate.thickness;
    std::vector<glm::vec3> points;
    std::vector<Ray> rays;
    points.reserve(footprint.size());
    rays.reserve(footprint.size());
    for (const glm::vec3& local : footprint) {
        points.push_back(pose.center + pose.rotation * local);
        rays.push_back(riseRay(points.back(), pose.normal, above, kRestBelow));
    }
    // The first looks all at once; the few that start inside the bone again one by one.
    std::vector<std::optional<SurfaceHit>> hits(rays.size());
    surface.pickMany(rays, hits);
    std::optional<float> highest;
    for (std::size_t i = 0; i < points.size(); ++i) {
        if (const auto rise = riseSeen(surface, points[i], pose.normal, above, kRestBelow, hits[i])) {
            highest = std::max(highest.value_or(*rise), *rise);
        }
    }
    pose.boneUnder = highest.has_value();
    if (highest) {
        pose.lift = *highest;
        pose.center += *highest * pose.normal;
    }
    return pose;
}

} // namespace platefit
