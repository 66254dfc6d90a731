// The path a plate lies along: both sides of the centre traced by the chosen
// method, resampled by arc length and joined around the centre sample, then
// closed into the plate's centreline, traced further while that centreline
// (shorter than the path over a groove) does not yet cover the plate.
#include "planning/plate/plate_path.h"

#include <algorithm>
#include <cmath>
#include <cstddef>

#include "mesh/unit_vector.h"
#include "planning/plate/detail/baseline_trace.h"
#include "planning/plate/plate_centreline.h"

namespace platefit {

namespace {

using baseline_detail::SidePath;
using baseline_detail::SideRequest;

Baseline centreOnly(const Placement& placement, std::string problem)
{
    Baseline baseline;
    baseline.samples.push_back({placement.centre, placement.normal, 0.0f});
    baseline.problem = std::move(problem);
    return baseline;
}

// A groove takes the path down and up again; this many retraces cover any the
// plate can span.
constexpr int kCoveringRounds = 4;

SidePath traceSide(const Surface& surface, const BaselineRequest& request, const Placement& placement,
                   int side, float length)
{
    SideRequest sideRequest{placement, side, length, request.accuracy, {}, std::max(0.0f, request.maxSpan)};
    for (const auto& marker : request.markers) {
        if (float(side) * marker.s > 1e-6f) {
            sideRequest.markers.push_back(marker);
        }
    }
    std::sort(sideRequest.markers.begin(), sideRequest.markers.end(),
              [](const EditedMarker& a, const EditedMarker& b) { return std::abs(a.s) < std::abs(b.s); });
    return request.method == BaselineMethod::Walk ? baseline_detail::walkSide(surface, sideRequest)
                                                  : baseline_detail::cascadeSide(surface, sideRequest);
}

// Joins one side's points (s >= 0, ordered outward) to the centre-out list
// `joined`: the -D side reversed and negated in front, the +D side behind.
void appendSide(std::vector<BaselineSample>& joined, std::vector<BaselineSample> side, int direction)
{
    if (direction > 0) {
        joined.insert(joined.end(), side.begin(), side.end());
        return;
    }
    for (auto& sample : side) {
        sample.s = -sample.s;
    }
    joined.insert(joined.begin(), side.rbegin(), side.rend());
}

// Adds a traced side to the baseline: its samples, trace, spans and problem.
void addSide(Baseline& baseline, const SidePath& path, int side, float length, float accuracy)
{
    const float reached = path.points.back().s;
    if (!path.problem.empty() && reached < length - 1e-3f) {
        baseline.problem += (baseline.problem.empty() ? "" : "; ") + path.problem;
        if (!baseline.end || reached < baseline.end->distance) {
            baseline.end = SurfaceEnd{side, reached};
        }
    }
    appendSide(baseline.samples, baseline_detail::resampleSide(path, accuracy, length), side);
    std::vector<BaselineSample> trace;
    float traced = 0.0f;
    for (std::size_t i = 1; i < path.points.size(); ++i) {
        // A step pulled back to the rim it stood on adds no length: one point there.
        if (path.points[i].s > traced + 1e-5f) {
            trace.push_back({path.points[i].p, path.points[i].n, path.points[i].s});
            traced = path.points[i].s;
        }
    }
    appendSide(baseline.trace, std::move(trace), side);
    for (const Span& span : path.spans) {
        baseline.spans.push_back(side > 0 ? span : Span{-span.toS, -span.fromS});
    }
    std::sort(baseline.spans.begin(), baseline.spans.end(),
              [](const Span& a, const Span& b) { return a.fromS < b.fromS; });
}

// A centre in a gap (a pick there) starts a span on each side: they are one gap.
void joinSpansAtCentre(std::vector<Span>& spans)
{
    for (std::size_t i = 1; i < spans.size(); ++i) {
        if (spans[i - 1].toS == 0.0f && spans[i].fromS == 0.0f) {
            spans[i - 1].toS = spans[i].toS;
            spans.erase(spans.begin() + std::ptrdiff_t(i));
            return;
        }
    }
}

} // namespace

Baseline computeBaseline(const Surface& surface, const BaselineRequest& request)
{
    Placement placement = request.placement;
    placement.normal = unitOr(placement.normal, glm::vec3(0.0f, 0.0f, 1.0f));
    placement.direction = reprojectDirection(placement.direction, placement.normal);
    const float accuracy = request.accuracy, halfLength = request.halfLength;
    if (!(accuracy > 0.0f) || !std::isfinite(accuracy)) {
        return centreOnly(placement, "the accuracy must be a positive number of mm");
    }
    if (!(halfLength >= 0.0f) || !std::isfinite(halfLength)) {
        return centreOnly(placement, "the baseline length must be a non-negative number of mm");
    }

    // Each side traced once, and again further when the plate's centreline
    // (shorter than the path over a groove) does not yet cover it.
    float lengths[2] = {std::max(0.0f, halfLength - request.shift),
                        std::max(0.0f, halfLength + request.shift)};
    SidePath paths[2] = {traceSide(surface, request, placement, -1, lengths[0]),
                         traceSide(surface, request, placement, 1, lengths[1])};
    for (int round = 0;; ++round) {
        Baseline baseline = centreOnly(placement, {});
        baseline.trace = baseline.samples;
        baseline.shift = request.shift;
        addSide(baseline, paths[0], -1, lengths[0], accuracy);
        addSide(baseline, paths[1], 1, lengths[1], accuracy);
        joinSpansAtCentre(baseline.spans);
        if (!(request.closingRadius > 0.0f)) {
            return baseline;
        }
        baseline.centreline = closePath(baseline, request.closingRadius, &surface, request.closingHalfWidth);
        const float middle = sigmaOfS(baseline.centreline, request.shift);
        const float shortBy[2] = {baseline.centreline.front().sigma - (middle - halfLength),
                                  middle + halfLength - baseline.centreline.back().sigma};
        bool extended = false;
        for (const int k : {0, 1}) {
            // A side that ended early stays as it is: its problem says why.
            if (shortBy[k] > 1e-3f && paths[k].problem.empty() && round < kCoveringRounds) {
                lengths[k] += shortBy[k] + accuracy;
                paths[k] = traceSide(surface, request, placement, 2 * k - 1, lengths[k]);
                extended = true;
            }
        }
        if (!extended) {
            return baseline;
        }
    }
}

} // namespace platefit
