// Shares of work run at once: each exactly once, and a share's exception
// reaches the caller once all have ended; work run beside helper threads.
#include <doctest/doctest.h>

#include <atomic>
#include <stdexcept>
#include <thread>
#include <vector>

#include "core/parallel_shares.h"

using namespace platefit;

TEST_CASE("every share runs once, on threads of their own")
{
    for (const std::size_t shares : {std::size_t{0}, std::size_t{1}, std::size_t{5}}) {
        std::vector<std::atomic<int>> runs(shares);
        runShares(shares, [&](std::size_t k) { runs[k].fetch_add(1); });
        for (const auto& count : runs) {
            CHECK(count.load() == 1);
        }
    }
}

TEST_CASE("an exception in a share is thrown again once every share has ended")
{
    std::atomic<int> ended{0};
    const auto job = [&](std::size_t k) {
        ended.fetch_add(1);
        if (k == 1) {
            throw std::runtime_error("share 1 failed");
        }
    };
    CHECK_THROWS_WITH(runShares(4, job), "share 1 failed");
    CHECK(ended.load() == 4);
}

TEST_CASE("shares for a count of items: at least one, never more than the hardware threads")
{
    const std::size_t hardware = std::max(1u, std::thread::hardware_concurrency());
    CHECK(sharesFor(0, 4) == 1);
    CHECK(sharesFor(3, 4) == 1);
    CHECK(sharesFor(8, 4) == std::min<std::size_t>(2, hardware));
    CHECK(sharesFor(1000000, 4) == hardware);
}

TEST_CASE("main runs on this thread beside helpers on threads of their own; an exception comes out after all")
{
    for (const std::size_t helpers : {std::size_t{0}, std::size_t{1}, std::size_t{3}}) {
        std::vector<std::atomic<int>> runs(helpers);
        std::vector<std::thread::id> helperThreads(helpers);
        std::thread::id mainThread;
        runBeside(
            helpers,
            [&](std::size_t k) {
                runs[k].fetch_add(1);
                helperThreads[k] = std::this_thread::get_id();
            },
            [&] { mainThread = std::this_thread::get_id(); });
        CHECK(mainThread == std::this_thread::get_id());
        for (std::size_t k = 0; k < helpers; ++k) {
            CHECK(runs[k].load() == 1);
            CHECK(helperThreads[k] != mainThread);
        }
    }
    std::atomic<int> ended{0};
    CHECK_THROWS_WITH(runBeside(
                          2,
                          [&](std::size_t k) {
                              ended.fetch_add(1);
                              if (k == 1) {
                                  throw std::runtime_error("helper 1 failed");
                              }
                          },
                          [&] { ended.fetch_add(1); }),
                      "helper 1 failed");
    CHECK(ended.load() == 3);
    CHECK_THROWS_WITH(runBeside(
                          1, [&](std::size_t) {}, [] { throw std::runtime_error("main failed"); }),
                      "main failed");
}
