// Looking for dips: a short ray down each underside point's normal from a
// little above it; bone met before the point is bone over the underside. All
// the rays of a plate are cast at once.
#include "planning/plate/detail/bone_clearance.h"

#include <cmath>

namespace platefit {

namespace {

// The bone is looked for this far above the underside: deeper, a point counts as this deep.
constexpr float kLook = 1.0f; // mm
// A ring's footprint is looked at on circles of these fractions of its radius, at this many points each.
constexpr float kFootprintRadii[] = {0.5f, 1.0f};
constexpr int kFootprintPoints = 12;

struct UndersidePoint {
    glm::vec3 p;
    glm::vec3 n; // away from the bone
    float sigma;
};

std::vector<UndersidePoint> undersidePoints(const PlateSpec& plate, const ChainOnBone& chain)
{
    std::vector<UndersidePoint> points;
    const float radius = 0.5f * plate.ringOuterDiameter;
    for (const RingOnBone& ring : chain.rings) {
        const glm::vec3 lateral = glm::cross(ring.direction, ring.normal);
        points.push_back({ring.centre, ring.normal, ring.sigma});
        for (const float fraction : kFootprintRadii) {
            for (int k = 0; k < kFootprintPoints; ++k) {
                const float angle = 6.2831853f * float(k) / float(kFootprintPoints);
                const float along = fraction * radius * std::cos(angle),
                            across = fraction * radius * std::sin(angle);
                points.push_back({ring.centre + along * ring.direction + across * lateral, ring.normal,
                                  ring.sigma + along});
            }
        }
    }
    for (const BarOnBone& bar : chain.bars) {
        for (const BarFrame& frame : bar.frames) {
            for (const float across : {-0.5f, 0.0f, 0.5f}) {
                points.push_back({frame.p + across * plate.barWidth * frame.lateral(), frame.n, frame.sigma});
            }
        }
    }
    return points;
}

} // namespace

std::vector<Dip> dipsIntoBone(const Surface& surface, const PlateSpec& plate, const ChainOnBone& chain,
                              float tolerance)
{
    const std::vector<UndersidePoint> points = undersidePoints(plate, chain);
    std::vector<Ray> rays;
    rays.reserve(points.size());
    for (const UndersidePoint& point : points) {
        rays.push_back({point.p + kLook * point.n, -point.n, 0.0f, kLook});
    }
    std::vector<std::optional<SurfaceHit>> hits(rays.size());
    surface.pickMany(rays, hits);
    std::vector<Dip> dips;
    for (std::size_t i = 0; i < points.size(); ++i) {
        if (!hits[i]) {
            continue;
        }
        // Met from inside: the look started in the bone.
        const bool fromInside = glm::dot(hits[i]->normal, rays[i].direction) > 0.0f;
        const float depth = fromInside ? kLook : kLook - hits[i]->distance;
        if (depth > tolerance) {
            dips.push_back({points[i].sigma, depth, fromInside});
        }
    }
    return dips;
}

} // namespace platefit
