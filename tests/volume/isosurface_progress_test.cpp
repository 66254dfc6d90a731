// The isosurface tells its progress: fractions of its layers that only grow,
// up to 1 at the end; and a cancel stops it within a layer or so, with no mesh.
#include <doctest/doctest.h>

#include <string>
#include <vector>

#include "support/recorded_progress.h"
#include "support/synthetic_volumes.h"
#include "volume/isosurface.h"

namespace platefit {
namespace {

using test::RecordedProgress;

Volume ballOf(int size)
{
    const float half = 0.5f * float(size - 1);
    return test::sampleVolume(glm::ivec3(size), glm::vec3(1.0f), glm::vec3(0.0f), glm::mat3(1.0f),
                              test::ballField(glm::vec3(half), 0.7f * half));
}

} // namespace

TEST_CASE("the isosurface reports growing fractions of its layers, ending at 1")
{
    for (int threads : {1, 3}) {
        RecordedProgress progress;
        const Isosurface s = extractIsosurface(ballOf(60), {0.0f, 1, true, threads, &progress});
        CHECK_FALSE(s.cancelled);
        CHECK_FALSE(s.mesh.empty());
        // The first slab reports as every slab's layers are counted: one thread
        // reports every layer (61 of them, from -1 to 59), three at least a third.
        REQUIRE(progress.fractions.size() >= (threads == 1 ? 62u : 20u));
        for (std::size_t k = 0; k < progress.fractions.size(); ++k) {
            CHECK(progress.stages[k] == "isosurface");
            CHECK(progress.fractions[k] > 0.0);
            CHECK(progress.fractions[k] <= 1.0);
            if (k > 0) {
                CHECK(progress.fractions[k] >= progress.fractions[k - 1]);
            }
        }
        CHECK(progress.fractions.back() == 1.0);
    }
}

TEST_CASE("a cancelled isosurface stops within a layer and gives no mesh")
{
    RecordedProgress progress(5); // cancelled once five layers are told
    const Isosurface s = extractIsosurface(ballOf(120), {0.0f, 1, true, 1, &progress});
    CHECK(s.cancelled);
    CHECK(s.mesh.empty());
    // One thread: the check after every layer stops it at the fifth of 121.
    CHECK(progress.fractions.size() == 5);
    CHECK(progress.fractions.back() < 0.1);
}

} // namespace platefit
