// The walk: march along the surface in steps shorter than the sample spacing,
// pull each step back onto the surface with a closest-point query of a radius
// just over the step (so it can never reach another sheet), and carry the
// direction along by projecting it onto the new tangent plane. Where the
// surface ends ahead, go on straight and look for bone again (a span).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>

#include "mesh/unit_vector.h"
#include "planning/plate/detail/baseline_trace.h"

namespace platefit::baseline_detail {

namespace {

// Between two steps the normal turns by less than this, even over a 90 deg edge
// (vertex normals there are blended, so it turns about 45 deg at a time).
const float kMinNormalAgreement = std::cos(glm::radians(60.0f));
// A step pulled back to the surface moves along the normal cone of the point
// it lands on; at a mesh boundary it is pulled back within the tangent plane.
const float kMinPullAlongNormal = std::cos(glm::radians(70.0f));
// Pulls shorter than this fraction of the step are rounding, not a boundary.
constexpr float kMeasurablePull = 0.2f;

enum class StepResult { Moved, SurfaceEnds, FoldsAway };

// Across a gap the straight line may miss the bone beyond by this much (its
// curve, a fragment that sits a little higher or lower) and still meet it.
constexpr float kSpanSearchRadius = 1.0f;

// A chord whose midpoint is off both end facets' planes by more than this, on
// the same side, cuts across a crease of the mesh.
constexpr float kCreaseTolerance = 0.002f;

struct WalkState {
    glm::vec3 p{0.0f};
    glm::vec3 n{0.0f};     // interpolated normal at p
    glm::vec3 facet{0.0f}; // normal of the triangle p lies on
    glm::vec3 d{0.0f};     // unit, tangent at p
    float s = 0.0f;
};

// Where the chord a -> b crosses the crease between a's facet plane and b's:
// the meeting point of the two planes and the plane through the chord along
// their mean normal. Empty when the chord stays on the surface.
std::optional<glm::vec3> creaseBetween(const glm::vec3& a, const glm::vec3& facetA, const glm::vec3& b,
                                       const glm::vec3& facetB)
{
    const glm::vec3 mid = 0.5f * (a + b);
    const float offA = glm::dot(facetA, mid - a), offB = glm::dot(facetB, mid - b);
    if (offA * offB <= 0.0f || std::max(std::abs(offA), std::abs(offB)) < kCreaseTolerance) {
        return std::nullopt;
    }
    const glm::vec3 section = glm::cross(b - a, facetA + facetB);
    const glm::vec3 c1 = glm::cross(facetB, section), c2 = glm::cross(section, facetA),
                    c3 = glm::cross(facetA, facetB);
    const float det = glm::dot(facetA, c1);
    if (std::abs(det) < 1e-6f * glm::length(section)) {
        return std::nullopt;
    }
    const glm::vec3 x =
        (glm::dot(facetA, a) * c1 + glm::dot(facetB, b) * c2 + glm::dot(section, a) * c3) / det;
    if (glm::distance(x, mid) > glm::distance(a, b)) {
        return std::nullopt;
    }
    return x;
}

class Walker {
public:
    Walker(const Surface& surface, float step, float maxSpan, SidePath& path)
        : m_surface(surface), m_step(step), m_maxSpan(maxSpan), m_points(path.points), m_spans(path.spans)
    {
    }

    float step() const { return m_step; }

    // Straight on from the state along its tangent, a step at a time, until bone
    // lies under (or over) the line again within the largest span; the state then
    // stands on it and the stretch is a span. False when there is none.
    bool crossGap(WalkState& state)
    {
        const int steps = boundedCount(std::floor((double(m_maxSpan) + 1e-4) / m_step));
        for (int k = 1; k <= steps; ++k) {
            const glm::vec3 q = state.p + float(k) * m_step * state.d;
            const auto hit = m_surface.closestPoint(q, kSpanSearchRadius);
            // Bone behind (the rim just left) or ahead (a wall) is not under the
            // line; bone facing another way is another sheet.
            if (!hit || std::abs(glm::dot(q - hit->point, state.d)) > 0.5f * m_step ||
                glm::dot(hit->normal, state.n) < kMinNormalAgreement) {
                continue;
            }
            const float from = state.s;
            state.s += glm::distance(hit->point, state.p);
            state.p = hit->point;
            state.n = hit->normal;
            state.facet = m_surface.faceNormal(hit->triangle);
            const glm::vec3 d = perpendicularTo(state.d, state.n);
            if (glm::length(d) > 1e-6f) {
                state.d = glm::normalize(d);
            }
            m_points.push_back({state.p, state.n, state.s, false});
            m_spans.push_back({from, state.s});
            return true;
        }
        return false;
    }

    // One step of `length` from the state along the unit tangent `heading`.
    StepResult advance(WalkState& state, const glm::vec3& heading, float length)
    {
        const glm::vec3 q = state.p + length * heading;
        const auto hit = m_surface.closestPoint(q, 1.05f * length + 1e-4f);
        if (!hit || glm::dot(hit->normal, state.n) < kMinNormalAgreement) {
            return hit ? StepResult::FoldsAway : StepResult::SurfaceEnds;
        }
        const glm::vec3 pull = q - hit->point;
        const float pullLength = glm::length(pull);
        const bool atBoundary = pullLength > kMeasurablePull * length &&
                                std::abs(glm::dot(pull, hit->normal)) < kMinPullAlongNormal * pullLength;
        const glm::vec3 d = perpendicularTo(heading, hit->normal);
        if (!atBoundary && glm::length(d) < 1e-6f) {
            return StepResult::FoldsAway;
        }
        if (const auto crease =
                creaseBetween(state.p, state.facet, hit->point, m_surface.faceNormal(hit->triangle))) {
            const auto onCrease = m_surface.closestPoint(*crease, 0.5f * length);
            if (onCrease && onCrease->distance < kCreaseTolerance) {
                state.s += glm::distance(onCrease->point, state.p);
                state.p = onCrease->point;
                m_points.push_back({state.p, onCrease->normal, state.s, false});
            }
        }
        state.s += glm::distance(hit->point, state.p);
        state.p = hit->point;
        state.n = hit->normal;
        state.facet = m_surface.faceNormal(hit->triangle);
        if (!atBoundary) {
            state.d = glm::normalize(d);
        }
        m_points.push_back({state.p, state.n, state.s, false});
        return atBoundary ? StepResult::SurfaceEnds : StepResult::Moved;
    }

private:
    const Surface& m_surface;
    float m_step;
    float m_maxSpan;
    std::vector<PathPoint>& m_points;
    std::vector<Span>& m_spans;
};

std::string stepProblem(StepResult result, float distance, int side)
{
    return result == StepResult::FoldsAway
               ? endMessage("surface folds away", distance, side, "a sharp fold or another sheet of bone")
               : endMessage("surface ends", distance, side);
}

// Every loop is bounded: a walk that makes no headway (a degenerate mesh)
// stops instead of spinning.
int stepBudget(float length, float step) { return boundedCount(4.0 * length / step) + 64; }

// Walks straight on (parallel transport) until the arc length reaches `target`.
std::optional<std::string> walkOn(Walker& walker, WalkState& state, float target, int side)
{
    for (int budget = stepBudget(target - state.s, walker.step()); state.s < target; --budget) {
        if (budget == 0) {
            return endMessage("the walk stalls", state.s, side);
        }
        const StepResult result = walker.advance(state, state.d, walker.step());
        if (result != StepResult::Moved && !walker.crossGap(state)) {
            return stepProblem(result, state.s, side);
        }
    }
    return std::nullopt;
}

// Walks toward a marker on the surface, heading each step at it, and ends on it.
std::optional<std::string> walkTo(Walker& walker, WalkState& state, const EditedMarker& marker, int side,
                                  const Surface& surface, std::vector<PathPoint>& points)
{
    char label[48];
    std::snprintf(label, sizeof label, "edited marker at s = %.1f mm", double(marker.s));
    const auto target = surface.closestPoint(marker.position, 5.0f * walker.step() + 1.0f);
    if (!target) {
        return std::string(label) + " is off the surface";
    }
    for (int budget = stepBudget(3.0f * glm::distance(state.p, target->point), walker.step());; --budget) {
        const glm::vec3 toTarget = target->point - state.p;
        const float distance = glm::length(toTarget);
        if (distance <= walker.step()) {
            state.s += distance;
            state.p = target->point;
            state.n = target->normal;
            state.facet = surface.faceNormal(target->triangle);
            const glm::vec3 d = perpendicularTo(distance > 0.0f ? toTarget / distance : state.d, state.n);
            if (glm::length(d) > 1e-6f) {
                state.d = glm::normalize(d);
            }
            points.push_back({state.p, state.n, state.s, true});
            return std::nullopt;
        }
        const glm::vec3 heading = perpendicularTo(toTarget, state.n);
        if (budget == 0 || glm::length(heading) < 1e-6f) {
            return std::string(label) + " cannot be reached along the surface";
        }
        const StepResult result = walker.advance(state, glm::normalize(heading), walker.step());
        if (result != StepResult::Moved && !walker.crossGap(state)) {
            return stepProblem(result, state.s, side);
        }
    }
}

} // namespace

SidePath walkSide(const Surface& surface, const SideRequest& request)
{
    SidePath path;
    const Placement& placement = request.placement;
    path.points.push_back({placement.centre, placement.normal, 0.0f, true});
    Walker walker(surface, std::min(0.25f, 0.25f * request.accuracy), request.maxSpan, path);
    const auto onSurface = surface.closestPoint(placement.centre, 0.01f);
    const glm::vec3 facet = onSurface ? surface.faceNormal(onSurface->triangle) : placement.normal;
    WalkState state{placement.centre, placement.normal, facet, float(request.side) * placement.direction,
                    0.0f};
    for (const auto& marker : request.markers) {
        if (auto problem = walkTo(walker, state, marker, request.side, surface, path.points)) {
            path.problem = *problem;
            return path;
        }
    }
    const float target = coveringLength(state.s, request.halfLength, request.accuracy);
    if (auto problem = walkOn(walker, state, target, request.side)) {
        path.problem = *problem;
    }
    return path;
}

} // namespace platefit::baseline_detail
