// The cascade, the original tool's method kept as the reference: parallel rays
// along -N from a line lifted above the centre, one every `accuracy` mm; the
// nearest hit of each is a path point. It cannot follow a surface that turns
// away from N (the rays graze or miss it); that is reported instead of hidden.
// Over a gap (rays that miss, strike the bone's far side or drop far) it looks
// on for a ray that lands on bone again, within the largest span: a span.
// Edited markers are not applied by this method.
#include <algorithm>
#include <cmath>

#include "planning/plate/detail/baseline_trace.h"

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
    path.points.push_back({placement.centre, placement.normal, 0.0f, true});
    const float target = coveringLength(0.0f, request.halfLength, request.accuracy);
    // High enough for the surface to rise 45 deg over the whole half length.
    const float lift = std::max(request.halfLength, 5.0f);
    const glm::vec3 along = float(request.side) * request.accuracy * placement.direction;
    const auto cast = [&](int k) {
        const glm::vec3 origin = placement.centre + float(k) * along + lift * placement.normal;
        return surface.pick({origin, -placement.normal, 0.0f, 2.0f * lift});
    };
    // Why the hit of ray k does not continue the path from `previous`; empty when it does.
    const auto rejection = [&](const std::optional<SurfaceHit>& hit,
                               const PathPoint& previous) -> std::string {
        if (!hit) {
            return endMessage("cascade: a ray misses the surface", previous.s, request.side,
                              "a hole, the mesh edge or a steep drop");
        }
        const float rise = std::abs(glm::dot(hit->point - previous.p, placement.normal));
        if (glm::dot(hit->normal, placement.normal) < kMinFacing || rise > kMaxGap * request.accuracy) {
            return endMessage("cascade: the surface is too steep", previous.s, request.side,
                              "the rays graze it or drop to another part");
        }
        return {};
    };
    // On a steep surface the projected rays fall behind the arc length; give up
    // after covering the arc twice over in projection.
    const int rayCount = boundedCount(2.0 * std::ceil(double(target) / request.accuracy) + 2.0);
    const int spanRays = boundedCount(std::floor(double(request.maxSpan) / request.accuracy + 1e-4));
    for (int k = 1; k <= rayCount && path.points.back().s < target - 1e-3f; ++k) {
        const PathPoint previous = path.points.back();
        const auto hit = cast(k);
        const std::string problem = rejection(hit, previous);
        if (problem.empty() && glm::distance(hit->point, previous.p) <= kMaxGap * request.accuracy) {
            path.points.push_back(
                {hit->point, hit->normal, previous.s + glm::distance(hit->point, previous.p), false});
            continue;
        }
        // A gap: the first ray beyond it that lands on bone continuing the path,
        // within the largest span of the last hit, ends a span.
        std::optional<SurfaceHit> beyond;
        for (int j = k + 1; j - k + 1 <= spanRays && !beyond; ++j) {
            if (const auto next = cast(j); rejection(next, previous).empty()) {
                beyond = next;
                k = j;
            }
        }
        if (!beyond) {
            path.problem = problem.empty()
                               ? endMessage("cascade: the surface is too steep", previous.s, request.side,
                                            "the rays graze it or drop to another part")
                               : problem;
            return path;
        }
        const float s = previous.s + glm::distance(beyond->point, previous.p);
        path.points.push_back({beyond->point, beyond->normal, s, false});
        path.spans.push_back({previous.s, s});
    }
    if (path.points.back().s < target - 1e-3f) {
        path.problem = endMessage("cascade: the surface is too steep", path.points.back().s, request.side,
                                  "the rays graze it");
    }
    return path;
}

} // namespace platefit::baseline_detail
