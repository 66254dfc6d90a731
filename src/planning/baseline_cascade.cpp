// The cascade, the original tool's method kept as the reference: parallel rays
// along -N from a line lifted above the centre, one every `accuracy` mm; the
// nearest hit of each is a path point. It cannot follow a surface that turns
// away from N (the rays graze or miss it) and falls through holes; both are
// reported instead of hidden. Edited markers are not applied by this method.
#include <algorithm>
#include <cmath>

#include "planning/baseline_trace.h"

namespace platefit::baseline_detail {

namespace {

// A hit whose normal is this far from N was struck at a grazing angle.
const float kMinFacing = std::cos(glm::radians(80.0f));
// Consecutive hits farther apart than this many spacings lie on different
// parts of the bone (a drop, a hole's far side).
constexpr float kMaxGap = 3.0f;

} // namespace

SidePath cascadeSide(const Surface& surface, const SideRequest& request)
{
    SidePath path;
    const Placement& placement = request.placement;
    path.points.push_back({placement.center, placement.normal, 0.0f, true});
    const float target = coveringLength(0.0f, request.halfLength, request.accuracy);
    // High enough for the surface to rise 45 deg over the whole half length.
    const float lift = std::max(request.halfLength, 5.0f);
    const glm::vec3 along = float(request.side) * request.accuracy * placement.direction;
    // On a steep surface the projected rays fall behind the arc length; give up
    // after covering the arc twice over in projection.
    const int rayCount = 2 * int(std::ceil(target / request.accuracy)) + 2;
    for (int k = 1; k <= rayCount && path.points.back().s < target - 1e-3f; ++k) {
        const PathPoint previous = path.points.back();
        const glm::vec3 origin = placement.center + float(k) * along + lift * placement.normal;
        const auto hit = surface.pick({origin, -placement.normal, 0.0f, 2.0f * lift});
        if (!hit) {
            path.problem = endMessage("cascade: a ray misses the surface", previous.s, request.side,
                                      "a hole, the mesh edge or a steep drop");
            return path;
        }
        const float gap = glm::distance(hit->point, previous.p);
        if (glm::dot(hit->normal, placement.normal) < kMinFacing || gap > kMaxGap * request.accuracy) {
            path.problem = endMessage("cascade: the surface is too steep", previous.s, request.side,
                                      "the rays graze it or drop to another part");
            return path;
        }
        path.points.push_back({hit->point, hit->normal, previous.s + gap, false});
    }
    if (path.points.back().s < target - 1e-3f) {
        path.problem = endMessage("cascade: the surface is too steep", path.points.back().s, request.side,
                                  "the rays graze it");
    }
    return path;
}

} // namespace platefit::baseline_detail
