// Work split into shares that run at once, one thread each.
#pragma once

#include <algorithm>
#include <cstddef>
#include <exception>
#include <mutex>
#include <system_error>
#include <thread>
#include <vector>

namespace platefit {

// The first exception thrown by any of several shares of work, kept to be
// thrown again once they have all ended.
class FirstFailure {
public:
    template <class Work> void guard(const Work& work) noexcept
    {
        try {
            work();
        } catch (...) {
            const std::lock_guard lock(m_mutex);
            if (!m_failure) {
                m_failure = std::current_exception();
            }
        }
    }

    void rethrow() const
    {
        if (m_failure) {
            std::rethrow_exception(m_failure);
        }
    }

private:
    std::mutex m_mutex;
    std::exception_ptr m_failure;
};

// Threads running job(k) for k in [0, count), started in order until one
// cannot be (then no more are tried); each share's exception goes to failure.
template <class Job>
std::vector<std::jthread> startShares(std::size_t count, FirstFailure& failure, const Job& job)
{
    std::vector<std::jthread> workers;
    for (std::size_t k = 0; k < count; ++k) {
        try {
            workers.emplace_back([&failure, &job, k] { failure.guard([&] { job(k); }); });
        } catch (const std::system_error&) {
            break; // no more threads to be had
        }
    }
    return workers;
}

// Runs job(k) for every k in [0, shares) at once, each on a thread of its own
// (the last on this thread, and any whose thread cannot be started too), and
// returns when all have ended. An exception thrown by a share (out of memory,
// say) is thrown again here, the first one, once every share has ended.
template <class Job> void runShares(std::size_t shares, const Job& job)
{
    FirstFailure failure;
    {
        const std::vector<std::jthread> workers = startShares(shares > 0 ? shares - 1 : 0, failure, job);
        for (std::size_t k = workers.size(); k < shares; ++k) {
            failure.guard([&] { job(k); });
        }
    } // the workers are joined here
    failure.rethrow();
}

// Runs main() on this thread beside helper(k) for every k in [0, helpers),
// each on a thread of its own, and returns when all have ended. A helper whose
// thread cannot be started is not run at all: main must get the work done
// without it, and must make the helpers end (when it fails too). The first
// exception thrown by any of them is thrown again here once all have ended.
template <class Helper, class Main>
void runBeside(std::size_t helpers, const Helper& helper, const Main& main)
{
    FirstFailure failure;
    {
        const std::vector<std::jthread> workers = startShares(helpers, failure, helper);
        failure.guard(main);
    } // the workers are joined here
    failure.rethrow();
}

// The threads worth using for `items` independent items of work, at least
// `minimumPerThread` each: one per hardware thread at most, and at least one.
inline std::size_t sharesFor(std::size_t items, std::size_t minimumPerThread)
{
    const std::size_t hardware = std::max(1u, std::thread::hardware_concurrency());
    return std::max<std::size_t>(1, std::min(hardware, items / std::max<std::size_t>(1, minimumPerThread)));
}

// Where share `share` of `shares` begins when `items` are split into runs as
// even as can be (the share after the last begins at `items`).
inline std::size_t shareStart(std::size_t items, std::size_t share, std::size_t shares)
{
    return items * share / shares;
}

} // namespace platefit
