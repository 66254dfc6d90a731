// Resampling a traced side by arc length: the fine polyline becomes samples
// `accuracy` mm apart, each with its normal interpolated between path points.
#include <algorithm>
#include <cmath>

#include "planning/plate/detail/baseline_trace.h"

#include "core/limits.h"

namespace platefit::baseline_detail {

namespace {

// Walks a path by increasing s; at() must be called with non-decreasing s.
class PathCursor {
public:
    explicit PathCursor(const std::vector<PathPoint>& points) : m_points(points) {}

    BaselineSample at(float s)
    {
        while (m_next + 1 < m_points.size() && m_points[m_next].s < s) {
            ++m_next;
        }
        const PathPoint& b = m_points[m_next];
        const PathPoint& a = m_points[m_next == 0 ? 0 : m_next - 1];
        const float span = b.s - a.s;
        const float t = span > 0.0f ? std::clamp((s - a.s) / span, 0.0f, 1.0f) : 1.0f;
        const glm::vec3 n = (1.0f - t) * a.n + t * b.n;
        const float length = glm::length(n);
        return {(1.0f - t) * a.p + t * b.p, length > 0.0f ? n / length : b.n, s};
    }

private:
    const std::vector<PathPoint>& m_points;
    std::size_t m_next = 0;
};

} // namespace

float coveringLength(float lastKnot, float halfLength, float accuracy)
{
    if (lastKnot >= halfLength) {
        return lastKnot;
    }
    // The small slack keeps a halfLength that is a multiple of accuracy from
    // asking for one sample more.
    return lastKnot + std::ceil((halfLength - lastKnot) / accuracy - 1e-4f) * accuracy;
}

int boundedCount(double ratio)
{
    return ratio >= double(limits::kMaxTraceSteps) ? limits::kMaxTraceSteps : ratio > 0.0 ? int(ratio) : 0;
}

std::vector<BaselineSample> resampleSide(const SidePath& path, float accuracy, float halfLength)
{
    std::vector<BaselineSample> samples;
    if (path.points.empty()) {
        return samples;
    }
    PathCursor cursor(path.points);
    float knotS = 0.0f;
    for (std::size_t i = 1; i < path.points.size(); ++i) {
        if (!path.points[i].knot) {
            continue;
        }
        const float gap = path.points[i].s - knotS;
        const int steps = std::max(1, boundedCount(std::round(double(gap) / accuracy)));
        for (int k = 1; k < steps; ++k) {
            samples.push_back(cursor.at(knotS + gap * float(k) / float(steps)));
        }
        samples.push_back({path.points[i].p, path.points[i].n, path.points[i].s});
        knotS = path.points[i].s;
    }
    const float reached = path.points.back().s;
    const float wanted = std::min(reached, coveringLength(knotS, halfLength, accuracy));
    const int beyond = boundedCount(std::floor((double(wanted) + 1e-3 - knotS) / accuracy));
    for (int k = 1; k <= beyond; ++k) {
        samples.push_back(cursor.at(std::min(knotS + float(k) * accuracy, reached)));
    }
    const float last = samples.empty() ? 0.0f : samples.back().s;
    if (!path.problem.empty() && reached > last + 1e-3f) {
        const PathPoint& end = path.points.back();
        samples.push_back({end.p, end.n, end.s});
    }
    return samples;
}

} // namespace platefit::baseline_detail
