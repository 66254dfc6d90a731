// Tracing a fracture line through its drawn points with the baseline's walk,
// and the questions asked of it: a point at an arc length, the nearest point,
// the way across, which side a point lies on.
#include "planning/plate/fracture.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "mesh/unit_vector.h"
#include "planning/bone/outer_pick.h"
#include "planning/plate/detail/baseline_trace.h"

namespace platefit {

namespace {

using baseline_detail::PathPoint;

// Drawn points closer than this are one (a double click ending the line).
constexpr float kSamePoint = 1e-3f;

// The walk from one drawn point to the next, as it heads for an edited
// marker; empty when it cannot get there.
std::optional<std::vector<PathPoint>> walkStretch(const Surface& surface, const OuterHit& from,
                                                  const OuterHit& to, float maxSpan)
{
    const Placement start{from.point, from.normal, reprojectDirection(to.point - from.point, from.normal)};
    const EditedMarker target{glm::distance(from.point, to.point), to.point};
    const baseline_detail::SideRequest request{start, 1, 0.0f, 1.0f, {target}, maxSpan};
    baseline_detail::SidePath walked = baseline_detail::walkSide(surface, request);
    if (!walked.problem.empty()) {
        return std::nullopt;
    }
    return std::move(walked.points);
}

// A stretch with an end in a gap. Between two such ends the line runs straight
// across the air at the outer level, along the gap. From one in a gap to one
// on bone it is walked from the gap's end (the walk crosses the gap to the
// bone; toward a point in the air it would stop on the rim nearest it), and
// turned to run from `from` to `to`.
std::optional<std::vector<PathPoint>> gapStretch(const Surface& surface, const OuterHit& from,
                                                 const OuterHit& to, float maxSpan)
{
    if (from.inGap && to.inGap) {
        return std::vector<PathPoint>{{from.point, from.normal, 0.0f, true},
                                      {to.point, to.normal, glm::distance(from.point, to.point), true}};
    }
    if (from.inGap) {
        return walkStretch(surface, from, to, maxSpan);
    }
    auto back = walkStretch(surface, to, from, maxSpan);
    if (!back) {
        return std::nullopt;
    }
    const float length = back->back().s;
    std::vector<PathPoint> stretch(back->rbegin(), back->rend());
    for (PathPoint& point : stretch) {
        point.s = length - point.s;
    }
    return stretch;
}

// Appends a stretch (its s from 0 at its start) to the line's path; the
// stretch's last point is the drawn point it ends on.
void appendStretch(FractureLine& line, const std::vector<PathPoint>& stretch)
{
    const float start = line.length();
    for (std::size_t i = 1; i < stretch.size(); ++i) {
        const BaselineSample sample{stretch[i].p, stretch[i].n, start + stretch[i].s};
        // A step pulled back to the rim it stood on adds no length.
        if (sample.s > line.path.back().s + 1e-5f) {
            line.path.push_back(sample);
        } else if (i + 1 == stretch.size()) {
            line.path.back() = {sample.p, sample.n, line.path.back().s};
        }
    }
    line.pointS.push_back(line.length());
}

// The position and normal at arc length s, between the path's points.
BaselineSample pathAt(const std::vector<BaselineSample>& path, float s)
{
    const auto after = std::upper_bound(path.begin(), path.end(), s,
                                        [](float value, const BaselineSample& p) { return value < p.s; });
    if (after == path.begin()) {
        return path.front();
    }
    if (after == path.end()) {
        return path.back();
    }
    const BaselineSample& a = *(after - 1);
    const BaselineSample& b = *after;
    const float t = (s - a.s) / (b.s - a.s);
    return {glm::mix(a.p, b.p, t), unitOr(glm::mix(a.n, b.n, t), b.n), s};
}

// The arc length of the line's point nearest q, and how far q is from it.
std::pair<float, float> nearestS(const FractureLine& line, const glm::vec3& q)
{
    float bestS = 0.0f, best = std::numeric_limits<float>::infinity();
    for (std::size_t i = 0; i + 1 < line.path.size(); ++i) {
        const BaselineSample& a = line.path[i];
        const BaselineSample& b = line.path[i + 1];
        const glm::vec3 ab = b.p - a.p;
        const float t = std::clamp(glm::dot(q - a.p, ab) / std::max(glm::dot(ab, ab), 1e-12f), 0.0f, 1.0f);
        const float distance = glm::distance(q, a.p + t * ab);
        if (distance < best) {
            best = distance;
            bestS = a.s + t * (b.s - a.s);
        }
    }
    return {bestS, best};
}

float distanceToLine(const FractureLine& line, const glm::vec3& q)
{
    if (line.path.empty()) {
        return std::numeric_limits<float>::infinity();
    }
    return line.hasDirection() ? nearestS(line, q).second : glm::distance(q, line.path.front().p);
}

} // namespace

Expected<FractureLine> traceFracture(const Surface& surface, const std::vector<glm::vec3>& points,
                                     float maxSpan)
{
    FractureLine line;
    std::vector<OuterHit> hits;
    for (std::size_t i = 0; i < points.size(); ++i) {
        auto hit =
            snapToOuterSurface(surface, points[i], "fracture point " + std::to_string(i + 1), 0.5f * maxSpan);
        if (!hit) {
            return Error{hit.error()};
        }
        if (hits.empty() || glm::distance(hit->point, hits.back().point) > kSamePoint) {
            hits.push_back(*hit);
            line.points.push_back(hit->point);
        }
    }
    if (hits.empty()) {
        return line;
    }
    line.path.push_back({hits.front().point, hits.front().normal, 0.0f});
    line.pointS.push_back(0.0f);
    for (std::size_t i = 0; i + 1 < hits.size(); ++i) {
        const bool inGap = hits[i].inGap || hits[i + 1].inGap;
        if (auto stretch = inGap ? gapStretch(surface, hits[i], hits[i + 1], maxSpan)
                                 : walkStretch(surface, hits[i], hits[i + 1], maxSpan)) {
            appendStretch(line, *stretch);
            continue;
        }
        line.warnings.push_back("the walk cannot follow the bone from fracture point " +
                                std::to_string(i + 1) + " to point " + std::to_string(i + 2) +
                                ": that stretch is drawn straight");
        const float chord = glm::distance(hits[i].point, hits[i + 1].point);
        appendStretch(line, {{hits[i].point, hits[i].normal, 0.0f, true},
                             {hits[i + 1].point, hits[i + 1].normal, chord, true}});
    }
    return line;
}

LinePoint lineAt(const FractureLine& line, float s)
{
    if (line.path.empty()) {
        return {};
    }
    const float at = std::clamp(s, 0.0f, line.length());
    const BaselineSample here = pathAt(line.path, at);
    const glm::vec3 chord = pathAt(line.path, std::min(line.length(), at + kTangentWindowMm)).p -
                            pathAt(line.path, std::max(0.0f, at - kTangentWindowMm)).p;
    return {here.p, here.n, unitOr(chord, glm::vec3(1.0f, 0.0f, 0.0f)), at};
}

std::optional<LinePoint> nearestOnLine(const FractureLine& line, const glm::vec3& q)
{
    if (!line.hasDirection()) {
        return std::nullopt;
    }
    return lineAt(line, nearestS(line, q).first);
}

glm::vec3 acrossDirection(const LinePoint& at) { return reprojectDirection(glm::cross(at.n, at.t), at.n); }

LineOffset offsetFromLine(const LinePoint& at, const glm::vec3& q)
{
    const glm::vec3 d = q - at.p;
    const glm::vec3 inPlane = d - glm::dot(d, at.n) * at.n;
    return {glm::dot(inPlane, acrossDirection(at)) >= 0.0f ? 1 : -1, glm::length(inPlane)};
}

bool withinReach(const FractureLine& line, const glm::vec3& q, float reach)
{
    return distanceToLine(line, q) <= reach;
}

std::optional<std::size_t> lineWithinReach(const std::vector<FractureLine>& lines, const glm::vec3& q,
                                           float reach)
{
    std::optional<std::size_t> nearest;
    float best = reach;
    for (std::size_t i = 0; i < lines.size(); ++i) {
        const float distance = distanceToLine(lines[i], q);
        if (distance <= best) {
            best = distance;
            nearest = i;
        }
    }
    return nearest;
}

} // namespace platefit
