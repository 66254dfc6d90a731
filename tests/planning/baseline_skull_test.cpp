// The walk on the real skull (when the shared data is there): baselines at a
// dozen points picked from outside stay on the bone and are evenly spaced.
#include <doctest/doctest.h>

#include <filesystem>

#include "mesh/mesh_io.h"
#include "planning/baseline_checks.h"
#include "support/synthetic_surfaces.h"
#include "support/test_files.h"

using namespace platefit;
using namespace platefit::test;

TEST_CASE("skull: walk baselines at a dozen points are on the surface and evenly spaced")
{
    const auto path = sharedDataDir() / "skull_yahoo.stl";
    if (!std::filesystem::exists(path)) {
        MESSAGE("skipped: " << path.string() << " is absent");
        return;
    }
    auto loaded = loadMesh(path);
    REQUIRE(loaded.ok());
    const auto skull = surfaceOf(std::move(loaded->mesh));
    const glm::vec3 middle = skull->bounds().centre();
    int traced = 0, complete = 0;
    // Twelve directions around the skull (an icosahedron's corners); each ray
    // from outside toward the middle picks where a plate is placed.
    for (const auto& corner : sphereMesh(1.0f, 0).positions) {
        const glm::vec3 toward = -glm::normalize(corner);
        const auto hit = skull->pick({middle - 400.0f * toward, toward});
        if (!hit) {
            continue; // between the jaw and the skull, say
        }
        ++traced;
        const float angle = 30.0f * float(traced);
        const Baseline baseline =
            trace(*skull, hit->point, hit->normal, directionFromAngle(hit->normal, angle));
        CAPTURE(hit->point.x);
        CAPTURE(hit->point.y);
        CAPTURE(hit->point.z);
        CAPTURE(baseline.problem);
        checkWellFormed(*skull, baseline);
        complete += baseline.complete();
    }
    CHECK(traced >= 10);
    CHECK(complete >= traced - 2); // a plate may honestly run off a thin edge
    MESSAGE(complete << " of " << traced << " skull baselines complete");
}
