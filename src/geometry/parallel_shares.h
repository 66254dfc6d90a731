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

// Runs job(k) for every k in [0, shares) at once, each on a thread of its own
// (the last on this thread, and any whose thread cannot be started too), and
// returns when all have ended. An exception thrown by a share (out of memory,
// say) is thrown again here, the first one, once every share has ended.
template <class Job> void runShares(std::size_t shares, const Job& job)
{
    std::exception_ptr failure;
    std::mutex failureMutex;
    const auto guarded = [&](std::size_t k) {
        try {
            job(k);
        } catch (...) {
            const std::lock_guard lock(failureMutex);
            if (!failure) {
                failure = std::current_exception();
            }
        }
    };
    {
        std::vector<std::jthread> workers;
        for (std::size_t k = 0; k + 1 < shares; ++k) {
            try {
                workers.emplace_back(guarded, k);
            } catch (const std::system_error&) {
                guarded(k); // no thread to be had: this one does it
            }
        }
        if (shares > 0) {
            guarded(shares - 1);
        }
    } // the workers are joined here
    if (failure) {
        std::rethrow_exception(failure);
    }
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
