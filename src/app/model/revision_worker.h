// A worker thread that runs jobs from immutable snapshots so the UI never
// waits. Jobs carry a key (which plate, which surface) and a revision (which
// edit of it); a newer job for a key supersedes an older one that has not
// started, the UI polls once per frame and drops results whose revision is
// stale. Generic over the job function, so it is tested without geometry (and
// under ThreadSanitizer).
#pragma once

#include <algorithm>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <functional>
#include <memory>
#include <mutex>
#include <thread>
#include <utility>
#include <vector>

namespace platefit {

template <class Job, class Result> class RevisionWorker {
public:
    using JobFunction = std::function<Result(const Job&)>;

    struct Done {
        int key = 0;
        std::uint64_t revision = 0;
        Result result;
    };

    // finished, when given, is called on the worker's thread after each job's
    // result is ready to poll (the window's wake-up, so it need not poll to see it).
    explicit RevisionWorker(JobFunction function, std::function<void()> finished = {})
        : m_function(std::move(function)), m_finished(std::move(finished)), m_thread([this] { run(); })
    {
    }

    // Waits for a running job to finish (building takes milliseconds) and drops the rest.
    ~RevisionWorker()
    {
        {
            std::lock_guard lock(m_mutex);
            m_stopping = true;
        }
        m_wake.notify_all();
        m_thread.join();
    }

    RevisionWorker(const RevisionWorker&) = delete;
    RevisionWorker& operator=(const RevisionWorker&) = delete;

    // Queues a job; replaces a queued (not yet started) job with the same key.
    void submit(int key, std::uint64_t revision, Job job)
    {
        {
            std::lock_guard lock(m_mutex);
            auto queued = std::find_if(m_queue.begin(), m_queue.end(),
                                       [key](const Pending& p) { return p.key == key; });
            if (queued != m_queue.end()) {
                queued->revision = revision;
                queued->job = std::make_shared<const Job>(std::move(job));
            } else {
                m_queue.push_back({key, revision, std::make_shared<const Job>(std::move(job))});
            }
        }
        m_wake.notify_one();
    }

    // Everything finished since the last call, oldest first. Never blocks on a build.
    std::vector<Done> poll()
    {
        std::lock_guard lock(m_mutex);
        return std::exchange(m_done, {});
    }

    // True while a job is queued or running (for the "building" indicator).
    bool busy() const
    {
        std::lock_guard lock(m_mutex);
        return m_running || !m_queue.empty();
    }

    // Blocks until the queue is empty and nothing runs; for --frames and tests.
    void waitIdle()
    {
        std::unique_lock lock(m_mutex);
        m_idle.wait(lock, [this] { return !m_running && m_queue.empty(); });
    }

private:
    struct Pending {
        int key = 0;
        std::uint64_t revision = 0;
        std::shared_ptr<const Job> job;
    };

    void run()
    {
        std::unique_lock lock(m_mutex);
        while (true) {
            m_wake.wait(lock, [this] { return m_stopping || !m_queue.empty(); });
            if (m_stopping) {
                return;
            }
            Pending next = std::move(m_queue.front());
            m_queue.pop_front();
            m_running = true;
            lock.unlock(); // the build runs with no lock held
            Result result = m_function(*next.job);
            lock.lock();
            m_running = false;
            m_done.push_back({next.key, next.revision, std::move(result)});
            if (m_queue.empty()) {
                m_idle.notify_all();
            }
            if (m_finished) {
                lock.unlock();
                m_finished();
                lock.lock();
            }
        }
    }

    JobFunction m_function;
    std::function<void()> m_finished;
    mutable std::mutex m_mutex;
    std::condition_variable m_wake;
    std::condition_variable m_idle;
    std::deque<Pending> m_queue;
    std::vector<Done> m_done;
    bool m_running = false;
    bool m_stopping = false;
    std::thread m_thread; // last: starts after everything it uses exists
};

} // namespace platefit
