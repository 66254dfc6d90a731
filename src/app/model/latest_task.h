// One long piece of the viewer's file work at a time (an export, a mesh being
// opened) on a worker thread of its own, so the window keeps drawing: the
// task reports to its TaskProgress, which the status line's bar reads each
// frame; the UI polls once per frame for its result. A new start supersedes
// the task before it (its result is dropped, its progress told to cancel).
// Generic over the task, so it is tested without files.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <utility>

#include "app/model/revision_worker.h"
#include "app/model/task_progress.h"

namespace platefit {

template <class Job, class Result> class LatestTask {
public:
    // Runs on the worker thread; it must not throw (a failure is its Result).
    using TaskFunction = std::function<Result(const Job&, Progress&)>;

    // finished, when given, is called on the worker's thread once a task's
    // result is ready to poll (the window's wake-up).
    explicit LatestTask(TaskFunction function, std::function<void()> finished = {})
        : m_worker([function = std::move(function)](
                       const Running& running) { return function(running.job, *running.progress); },
                   std::move(finished))
    {
    }

    // Starts job; the task before it, if any, is dropped.
    void start(Job job)
    {
        drop();
        m_progress = std::make_shared<TaskProgress>();
        m_worker.submit(0, m_revision, Running{std::move(job), m_progress});
    }

    // Forgets the outstanding task: its result will not come out.
    void drop()
    {
        ++m_revision;
        if (m_progress) {
            m_progress->cancel();
        }
        m_progress.reset();
    }

    // True from start until its result is taken by poll (or it is dropped).
    bool outstanding() const { return m_progress != nullptr; }
    // How far the outstanding task is (nothing when there is none).
    std::optional<TaskProgress::Reading> progress() const
    {
        return m_progress ? std::optional(m_progress->read()) : std::nullopt;
    }

    // The outstanding task's result once it is finished (once); never blocks.
    std::optional<Result> poll()
    {
        std::optional<Result> result;
        for (auto& done : m_worker.poll()) {
            if (done.revision == m_revision && m_progress) {
                result = std::move(done.result);
                m_progress.reset();
            }
        }
        return result;
    }

    // Blocks until the worker is idle (for --frames and tests); poll then has the result.
    void waitIdle() { m_worker.waitIdle(); }

private:
    struct Running {
        Job job;
        std::shared_ptr<TaskProgress> progress;
    };

    std::shared_ptr<TaskProgress> m_progress; // the outstanding task's
    std::uint64_t m_revision = 0;
    RevisionWorker<Running, Result> m_worker; // last: its thread stops first
};

} // namespace platefit
