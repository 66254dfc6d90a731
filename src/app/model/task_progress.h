// The progress of one piece of the viewer's work on a worker thread, as the UI
// thread reads it each frame for the status line's bar: the stage and fraction
// the work last reported, and the Cancel the user may press.
#pragma once

#include <atomic>
#include <mutex>
#include <string>

#include "core/progress.h"

namespace platefit {

class TaskProgress final : public Progress {
public:
    void report(std::string_view stage, double fraction) override;
    bool cancelled() const override { return m_cancelled.load(std::memory_order_relaxed); }

    void cancel() { m_cancelled.store(true, std::memory_order_relaxed); }

    struct Reading {
        std::string stage; // empty until the work first reports
        double fraction = 0.0;
    };
    Reading read() const;

private:
    mutable std::mutex m_mutex;
    Reading m_last;
    std::atomic<bool> m_cancelled{false};
};

} // namespace platefit
