// The baseline's conventions (angles, carrying a direction to a new spot) and
// its assembly: both sides of the centre are traced by the chosen method,
// resampled by arc length and joined around the centre sample.
#include "planning/baseline.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdio>

#include "geometry/unit_vector.h"
#include "planning/baseline_trace.h"
#include "planning/plate_centreline.h"

namespace platefit {

namespace {

using baseline_detail::SidePath;
using baseline_detail::SideRequest;

glm::vec3 zeroAngleDirection(const glm::vec3& n)
{
    const glm::vec3 across = glm::cross(n, glm::vec3(0.0f, 0.0f, 1.0f));
    const float length = glm::length(across);
    if (length > 1e-6f) {
        return across / length;
    }
    return glm::vec3(1.0f, 0.0f, 0.0f); // N is parallel to Z, so X is tangent
}

std::string formatMm(float value)
{
    char text[32];
    std::snprintf(text, sizeof text, "%.1f", double(value));
    return text;
}

Baseline centreOnly(const Placement& placement, std::string problem)
{
    Baseline baseline;
    baseline.samples.push_back({placement.center, placement.normal, 0.0f});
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

namespace baseline_detail {

std::string endMessage(const std::string& what, float distance, int side, const std::string& why)
{
    std::string message =
        what + " " + formatMm(distance) + " mm from the centre toward " + (side > 0 ? "+D" : "-D");
    return why.empty() ? message : message + " (" + why + ")";
}

} // namespace baseline_detail

const char* methodName(BaselineMethod method) { return method == BaselineMethod::Walk ? "walk" : "cascade"; }

std::optional<BaselineMethod> parseMethod(const std::string& name)
{
    if (name == "walk") {
        return BaselineMethod::Walk;
    }
    if (name == "cascade") {
        return BaselineMethod::Cascade;
    }
    return std::nullopt;
}

glm::vec3 directionFromAngle(const glm::vec3& normal, float degrees)
{
    const glm::vec3 n = unitOr(normal, glm::vec3(0.0f, 0.0f, 1.0f));
    const glm::vec3 d0 = zeroAngleDirection(n);
    const float radians = glm::radians(degrees);
    return glm::normalize(std::cos(radians) * d0 + std::sin(radians) * glm::cross(n, d0));
}

// In [0, 360).
float angleOfDirection(const glm::vec3& normal, const glm::vec3& direction)
{
    const glm::vec3 n = unitOr(normal, glm::vec3(0.0f, 0.0f, 1.0f));
    const glm::vec3 d0 = zeroAngleDirection(n);
    float degrees = glm::degrees(std::atan2(glm::dot(direction, glm::cross(n, d0)), glm::dot(direction, d0)));
    if (degrees < 0.0f) {
        degrees += 360.0f;
    }
    return degrees >= 360.0f ? 0.0f : degrees;
}

glm::vec3 reprojectDirection(const glm::vec3& direction, const glm::vec3& newNormal)
{
    const glm::vec3 n = unitOr(newNormal, glm::vec3(0.0f, 0.0f, 1.0f));
    const glm::vec3 tangent = direction - glm::dot(direction, n) * n;
    // A direction along the new normal has no aim left in the plane: start from 0 deg.
    if (glm::length(tangent) <= 1e-4f * glm::length(direction) || !std::isfinite(glm::length(tangent))) {
        return directionFromAngle(n, 0.0f);
    }
    return glm::normalize(tangent);
}

float snapReach(const Surface& surface) { return std::max(5.0f, 0.05f * surface.bounds().diagonal()); }

Expected<SurfaceHit> snapToSurface(const Surface& surface, const glm::vec3& point, const std::string& what)
{
    const float reach = snapReach(surface);
    const auto hit = surface.closestPoint(point, reach);
    if (!hit) {
        return fail("no surface within " + formatMm(reach) + " mm of " + what + " (" + formatMm(point.x) +
                    ", " + formatMm(point.y) + ", " + formatMm(point.z) + ")");
    }
    return *hit;
}

Expected<Placement> placeOnSurface(const Surface& surface, const glm::vec3& point, const glm::vec3& direction,
                                   float gapReach)
{
    const auto hit = snapToOuterSurface(surface, point, "the centre", gapReach);
    if (!hit) {
        return Error{hit.error()};
    }
    return Placement{hit->point, hit->normal, reprojectDirection(direction, hit->normal)};
}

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
