// How far the bone rises under a point: looked for from above, and from higher
// up while the look starts inside the bone (a wall beside the plate's path).
#include <doctest/doctest.h>

#include "planning/baseline_checks.h"
#include "planning/ring_rest.h"
#include "support/test_meshes.h"

using namespace platefit;

TEST_CASE("the bone's rise under a point: a floor, a low wall, a wall taller than the looks")
{
    // A floor with its top at z = 0; beside the path, a block whose top is 5 mm
    // up and one 40 mm tall, both standing clear of the floor (their bottoms at
    // z = 0.5, so that every face is one surface's).
    TriMesh mesh = test::boxMesh({-20, -20, -4}, {20, 20, 0});
    appendMesh(mesh, test::boxMesh({4, -5, 0.5f}, {10, 5, 5}));
    appendMesh(mesh, test::boxMesh({-10, -5, 0.5f}, {-4, 5, 40}));
    const auto surface = test::surfaceOf(std::move(mesh));
    const glm::vec3 up(0, 0, 1);
    constexpr float above = 3.6f, below = 1.0f;

    const auto floor = boneRise(*surface, {0, 0, 0}, up, above, below);
    REQUIRE(floor.has_value());
    CHECK(*floor == doctest::Approx(0.0f).epsilon(1e-4));
    // The first look starts 3.6 mm up, inside the low block: from 7.2 mm it finds its top.
    const auto lowWall = boneRise(*surface, {7, 0, 0}, up, above, below);
    REQUIRE(lowWall.has_value());
    CHECK(*lowWall == doctest::Approx(5.0f).epsilon(1e-4));
    // Inside the tall block from every height looked from (3.6, 7.2, 14.4 mm):
    // it rises at least to the last of them.
    const auto tallWall = boneRise(*surface, {-7, 0, 0}, up, above, below);
    REQUIRE(tallWall.has_value());
    CHECK(*tallWall == doctest::Approx(14.4f).epsilon(1e-4));
    // Beyond the floor there is no bone.
    CHECK_FALSE(boneRise(*surface, {30, 0, 0}, up, above, below).has_value());
}
