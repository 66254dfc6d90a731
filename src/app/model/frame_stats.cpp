// Percentiles by nearest rank: the reported time is one a frame actually took.
#include "app/model/frame_stats.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace platefit {

double FrameStats::percentile(double p) const
{
    if (m_times.empty()) {
        return 0.0;
    }
    std::vector<double> sorted = m_times;
    std::sort(sorted.begin(), sorted.end());
    double rank = std::ceil(std::clamp(p, 0.0, 100.0) / 100.0 * static_cast<double>(sorted.size()));
    std::size_t index = rank < 1.0 ? 0 : static_cast<std::size_t>(rank) - 1;
    return sorted[std::min(index, sorted.size() - 1)];
}

std::string FrameStats::summary() const
{
    char text[128];
    std::snprintf(text, sizeof text, "frames %zu: median %.1f ms, p90 %.1f ms, max %.1f ms", m_times.size(),
                  median(), percentile(90.0), percentile(100.0));
    return text;
}

} // namespace platefit
