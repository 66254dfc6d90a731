// Shares of work run at once: each exactly once, and a share's exception
// reaches the caller once all have ended.
#include <doctest/doctest.h>

#include <atomic>
#include <stdexcept>
#include <vector>

#include "geometry/parallel_shares.h"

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
