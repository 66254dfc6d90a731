// The stretches with no bone under a plate: the path's spans, the crevices
// the centreline is lifted across (read from the path at the same arc
// length), and runs of stations, sorted and joined.
#include "planning/fit/detail/plate_spans.h"

#include <algorithm>
#include <optional>

namespace platefit {

namespace {

// A crack's span reaches this far (mm along the path) beyond its rims.
constexpr float kRimMargin = 0.25f;

const std::vector<BaselineSample>& bonePath(const Baseline& baseline)
{
    return baseline.trace.size() >= 2 ? baseline.trace : baseline.samples;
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

glm::vec3 bonePathPoint(const Baseline& baseline, float s)
{
    const std::vector<BaselineSample>& path = bonePath(baseline);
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

std::vector<Span> spansUnder(const Baseline& baseline, const std::vector<CentrelinePoint>& centreline,
                             float from, float to, float depth, float widestMouth)
{
    std::vector<Span> spans;
    for (const Span& span : baseline.spans) {
        if (span.toS > from && span.fromS < to) {
            spans.push_back(span);
        }
    }
    if (bonePath(baseline).empty()) {
        return spans;
    }
    // Each run of centreline points lifted off the path: a crevice across its
    // whole mouth when the mouth is narrow and the run deep somewhere (a crack:
    // its walls too steep for the plate), else only where it is deep (a broad
    // concavity bridged: what is not deep is bone under the plate, a gap).
    const auto depthAt = [&](const CentrelinePoint& point) {
        return glm::distance(point.p, bonePathPoint(baseline, point.s));
    };
    for (std::size_t first = 0; first < centreline.size();) {
        if (centreline[first].onPath) {
            ++first;
            continue;
        }
        std::size_t end = first;
        float deepest = 0.0f;
        while (end < centreline.size() && !centreline[end].onPath) {
            deepest = std::max(deepest, depthAt(centreline[end++]));
        }
        if (deepest > depth && glm::distance(centreline[first].p, centreline[end - 1].p) <= widestMouth) {
            // From rim to rim (the points on the path either side), and a little
            // beyond: the underside right at a rim looks past its edge.
            const float fromS = centreline[first > 0 ? first - 1 : first].s;
            const float toS = centreline[end < centreline.size() ? end : end - 1].s;
            spans.push_back({fromS - kRimMargin, toS + kRimMargin});
        } else {
            std::optional<Span> deep;
            for (std::size_t k = first; k <= end; ++k) {
                if (k < end && depthAt(centreline[k]) > depth) {
                    deep = deep ? Span{deep->fromS, centreline[k].s} : Span{centreline[k].s, centreline[k].s};
                } else if (deep) {
                    spans.push_back(*deep);
                    deep.reset();
                }
            }
        }
        first = end;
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
