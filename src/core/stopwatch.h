// Wall-clock timing for the figures platefit reports (place timings, bench).
#pragma once

#include <chrono>

namespace platefit {

class Stopwatch {
public:
    // Milliseconds since construction or the last restart.
    double elapsedMs() const
    {
        return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - m_start).count();
    }
    void restart() { m_start = std::chrono::steady_clock::now(); }

private:
    std::chrono::steady_clock::time_point m_start = std::chrono::steady_clock::now();
};

} // namespace platefit
