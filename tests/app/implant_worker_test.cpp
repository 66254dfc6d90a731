// The worker's contract without geometry: results arrive, superseded jobs are
// dropped, shutdown while a job runs is clean, the finished call comes after
// the result. Also built under ThreadSanitizer.
#include <doctest/doctest.h>

#include <atomic>
#include <condition_variable>
#include <mutex>
#include <thread>
#include <vector>

#include "app/model/revision_worker.h"

namespace platefit {
namespace {

// Holds a job inside the worker until the test opens it.
class Gate {
public:
    void open()
    {
        {
            std::lock_guard lock(m_mutex);
            m_open = true;
        }
        m_changed.notify_all();
    }
    void wait()
    {
        std::unique_lock lock(m_mutex);
        m_changed.wait(lock, [this] { return m_open; });
    }

private:
    std::mutex m_mutex;
    std::condition_variable m_changed;
    bool m_open = false;
};

struct TestJob {
    int value = 0;
    Gate* gate = nullptr; // when set, the job waits for it
    std::atomic<bool>* started = nullptr;
};

using TestWorker = RevisionWorker<TestJob, int>;

// What every test job does: say it started, wait at its gate, give its value.
int runJob(const TestJob& job)
{
    if (job.started) {
        job.started->store(true);
    }
    if (job.gate) {
        job.gate->wait();
    }
    return job.value;
}

void waitUntil(const std::atomic<bool>& flag)
{
    while (!flag.load()) {
        std::this_thread::yield();
    }
}

} // namespace

TEST_CASE("a submitted job's result arrives with its key and revision")
{
    TestWorker worker([](const TestJob& job) { return job.value * 2; });
    worker.submit(7, 3, TestJob{21});
    worker.waitIdle();
    auto done = worker.poll();
    REQUIRE(done.size() == 1);
    CHECK(done[0].key == 7);
    CHECK(done[0].revision == 3);
    CHECK(done[0].result == 42);
    CHECK_FALSE(worker.busy());
    CHECK(worker.poll().empty()); // each result is handed out once
}

TEST_CASE("a newer job for the same key supersedes one that has not started")
{
    std::atomic<int> calls{0};
    Gate gate;
    std::atomic<bool> started{false};
    TestWorker worker([&](const TestJob& job) {
        ++calls;
        return runJob(job);
    });
    worker.submit(0, 1, TestJob{100, &gate, &started});
    waitUntil(started); // the worker is now busy with key 0
    worker.submit(1, 1, TestJob{1});
    worker.submit(2, 1, TestJob{20});
    worker.submit(1, 2, TestJob{2});
    worker.submit(1, 3, TestJob{3});
    CHECK(worker.busy());
    gate.open();
    worker.waitIdle();

    auto done = worker.poll();
    REQUIRE(done.size() == 3);
    CHECK(calls.load() == 3); // key 1 was built once, at its newest revision
    CHECK(done[0].key == 0);
    CHECK(done[1].key == 1); // key 1 keeps its place in the queue
    CHECK(done[1].revision == 3);
    CHECK(done[1].result == 3);
    CHECK(done[2].key == 2);
    CHECK(done[2].result == 20);
}

TEST_CASE("a job submitted while the same key is building is built afterwards")
{
    Gate gate;
    std::atomic<bool> started{false};
    TestWorker worker(runJob);
    worker.submit(5, 1, TestJob{1, &gate, &started});
    waitUntil(started);
    worker.submit(5, 2, TestJob{2});
    gate.open();
    worker.waitIdle();
    auto done = worker.poll();
    REQUIRE(done.size() == 2); // the UI drops revision 1 itself: it knows 2 is newer
    CHECK(done[0].revision == 1);
    CHECK(done[1].revision == 2);
    CHECK(done[1].result == 2);
}

TEST_CASE("destroying the worker while a job runs finishes that job and drops the queue")
{
    std::atomic<int> finished{0};
    Gate gate;
    std::atomic<bool> started{false};
    std::thread opener;
    {
        TestWorker worker([&](const TestJob& job) {
            int value = runJob(job);
            ++finished;
            return value;
        });
        worker.submit(0, 1, TestJob{1, &gate, &started});
        worker.submit(1, 1, TestJob{2});
        waitUntil(started);
        // Opened from another thread so the destructor below is already waiting.
        opener = std::thread([&gate] {
            std::this_thread::sleep_for(std::chrono::milliseconds(20));
            gate.open();
        });
    }
    opener.join();
    CHECK(finished.load() == 1); // the running job completed; the queued one never ran
}

TEST_CASE("a worker whose jobs are done shuts down without running anything again")
{
    std::atomic<int> calls{0};
    {
        TestWorker worker([&](const TestJob& job) {
            ++calls;
            return job.value;
        });
        worker.submit(1, 1, TestJob{7});
        worker.waitIdle();
        auto done = worker.poll();
        REQUIRE(done.size() == 1);
        CHECK(done[0].result == 7);
        CHECK_FALSE(worker.busy());
    } // the destructor wakes the idle thread and joins it (a hang fails by ctest's timeout)
    CHECK(calls.load() == 1);
}

TEST_CASE("finished is called after each job, once its result can be polled")
{
    std::mutex mutex;
    std::condition_variable called;
    std::vector<int> seenByCallback; // what poll() gave inside each call
    int calls = 0;
    TestWorker* self = nullptr;
    TestWorker worker(runJob, [&] {
        auto done = self->poll(); // the worker holds no lock while it calls
        std::lock_guard lock(mutex);
        for (const auto& d : done) {
            seenByCallback.push_back(d.result);
        }
        ++calls;
        called.notify_all();
    });
    self = &worker;
    worker.submit(1, 1, TestJob{10});
    worker.submit(2, 1, TestJob{20});
    std::unique_lock lock(mutex);
    called.wait(lock, [&] { return calls == 2; });
    // Each call found its job's result already there (so a woken window sees it).
    CHECK(seenByCallback == std::vector<int>{10, 20});
}

} // namespace platefit
