// The stretches with no bone under a plate: the path's spans, the runs of
// centreline points lifted far off the path (read from the path at the same
// arc length), and runs of stations, sorted and joined.
#include "planning/plate_spans.h"

#include <algorithm>
#include <optional>

namespace platefit {

namespace {

// The bone path's point at arc length s (linear between its points).
glm::vec3 pathAt(const std::vector<BaselineSample>& path, float s)
{
    const auto after = std::lower_bound(path.begin(), path.end(), s,
                                        [](const BaselineSample& sample, float at) { return sample.s < at; });
    if (after == path.begin()) {
        return path.front().p;
    }
    if (after == path.end()) {
        return path.back().p;
    }
    const BaselineSample& before = *(after - 1);
    const float u = after->s > before.s ? (s - before.s) / (after->s - before.s) : 0.0f;
    return glm::mix(before.p, after->p, u);
}

std::vector<Span> joined(std::vector<Span> spans, float join)
{
    std::sort(spans.begin(), spans.end(), [](const Span& a, const Span& b) { return a.fromS < b.fromS; });
    std::vector<Span> out;
    for (const Span& span : spans) {
        if (!out.empty() && span.fromS <= out.back().toS + join) {
            out.back().toS = std::max(out.back().toS, span.toS);
        } else {
            out.push_back(span);
        }
    }
    return out;
}

} // namespace

std::vector<Span> spansUnder(const Baseline& baseline, const std::vector<CentrelinePoint>& centreline, float from,
                             float to, float depth)
{
    std::vector<Span> spans;
    for (const Span& span : baseline.spans) {
        if (span.toS > from && span.fromS < to) {
            spans.push_back(span);
        }
    }
    const std::vector<BaselineSample>& path = baseline.trace.size() >= 2 ? baseline.trace : baseline.samples;
    if (path.empty()) {
        return spans;
    }
    std::optional<Span> crevice;
    for (const CentrelinePoint& point : centreline) {
        const bool deep = !point.onPath && glm::distance(point.p, pathAt(path, point.s)) > depth;
        if (deep) {
            crevice = crevice ? Span{crevice->fromS, point.s} : Span{point.s, point.s};
        } else if (crevice) {
            spans.push_back(*crevice);
            crevice.reset();
        }
    }
    if (crevice) {
        spans.push_back(*crevice);
    }
    std::erase_if(spans, [&](const Span& span) { return !(span.toS > from && span.fromS < to); });
    return joined(std::move(spans), 0.0f);
}

std::vector<Span> withStations(std::vector<Span> spans, std::vector<float> stations, float join)
{
    std::sort(stations.begin(), stations.end());
    for (std::size_t k = 0; k < stations.size();) {
        std::size_t last = k;
        while (last + 1 < stations.size() && stations[last + 1] - stations[last] <= join) {
            ++last;
        }
        spans.push_back({stations[k], stations[last]});
        k = last + 1;
    }
    return joined(std::move(spans), join);
}

} // namespace platefit
