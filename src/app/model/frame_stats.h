// Frame times of a --frames run, summarised for benchmarking (median, p90).
#pragma once

#include <string>
#include <vector>

namespace platefit {

class FrameStats {
public:
    void add(double milliseconds) { m_times.push_back(milliseconds); }
    std::size_t count() const { return m_times.size(); }

    // Nearest-rank percentile, p in [0, 100]; 0 when nothing was recorded.
    double percentile(double p) const;
    double median() const { return percentile(50.0); }

    // "frames 30: median 12.3 ms, p90 15.1 ms, max 40.2 ms"
    std::string summary() const;

private:
    std::vector<double> m_times;
};

} // namespace platefit
