// Triangles that cross, and those that only touch: the test of two triangles
// with its tolerance, and the search over a mesh (closed boxes apart, a box
// through another, a shell the edge checks also flag).
#include <doctest/doctest.h>

#include <cmath>

#include "mesh/self_intersection.h"
#include "support/synthetic_surfaces.h"

using namespace platefit;

namespace {

constexpr float kTolerance = 1e-4f;

// A triangle in the plane z = height, its corners around (x, y).
Triangle flat(float x, float y, float height)
{
    return {glm::vec3(x - 1, y - 1, height), glm::vec3(x + 1, y - 1, height), glm::vec3(x, y + 1, height)};
}

// A triangle in the plane y = 0 reaching from z = low to z = high over x in [-0.5, 0.5].
Triangle upright(float low, float high)
{
    return {glm::vec3(-0.5f, 0, low), glm::vec3(0.5f, 0, low), glm::vec3(0, 0, high)};
}

} // namespace

TEST_CASE("two triangles through each other cross where they meet")
{
    const auto point = trianglesCross(flat(0, 0, 0), upright(-1, 1), kTolerance);
    REQUIRE(point.has_value());
    CHECK(std::abs(point->z) < 1e-6f);
    CHECK(std::abs(point->y) < 1e-6f);
    CHECK(std::abs(point->x) < 0.5f);
    // The same pair the other way round.
    CHECK(trianglesCross(upright(-1, 1), flat(0, 0, 0), kTolerance).has_value());
}

TEST_CASE("touching, coplanar contact and float noise are not crossings")
{
    // A corner on the other's face, from above; the upright one ending on it.
    CHECK_FALSE(trianglesCross(flat(0, 0, 0), upright(0, 1), kTolerance));
    CHECK_FALSE(trianglesCross(flat(0, 0, 0), upright(1e-5f, 1), kTolerance));
    // Through the plane by 1e-5 mm only: noise.
    CHECK_FALSE(trianglesCross(flat(0, 0, 0), upright(-1e-5f, 1), kTolerance));
    // Through by 0.01 mm: a crossing.
    CHECK(trianglesCross(flat(0, 0, 0), upright(-0.01f, 1), kTolerance));
    // Coplanar and overlapping.
    CHECK_FALSE(trianglesCross(flat(0, 0, 0), flat(0.5f, 0, 0), kTolerance));
    // Through the plane, but beside the triangle.
    CHECK_FALSE(trianglesCross(flat(5, 0, 0), upright(-1, 1), kTolerance));
    // Parallel planes, and a degenerate triangle.
    CHECK_FALSE(trianglesCross(flat(0, 0, 0), flat(0, 0, 0.5f), kTolerance));
    const Triangle needle{glm::vec3(0, 0, -1), glm::vec3(0, 0, 1), glm::vec3(0, 0, 1)};
    CHECK_FALSE(trianglesCross(flat(0, 0, 0), needle, kTolerance));
}

TEST_CASE("a closed shell apart from another does not cross itself; one box through another does")
{
    TriMesh boxes = test::gridBoxMesh({0, 0, 0}, {4, 2, 1}, 0.5f);
    appendMesh(boxes, test::gridBoxMesh({0, 0, 1.0f}, {4, 2, 2}, 0.5f)); // touching along a face
    CHECK_FALSE(findSelfCrossing(boxes, kTolerance));
    CHECK_FALSE(findSelfCrossing(test::sphereMesh(10.0f, 4), kTolerance));

    // A third box through the end of the first two (its corners off their grids:
    // a face that meets the other's only along edges and corners only touches it).
    appendMesh(boxes, test::gridBoxMesh({3.3f, 0.7f, 0.35f}, {6, 1.35f, 1.65f}, 0.5f));
    const auto crossing = findSelfCrossing(boxes, kTolerance);
    REQUIRE(crossing.has_value());
    CHECK(crossing->first < crossing->second);
    // Where the third box's faces pass through the others' faces: within both.
    const glm::vec3 p = crossing->point;
    CHECK(p.x >= 3.3f - 1e-4f);
    CHECK(p.x <= 4.0f + 1e-4f);
    CHECK(p.y >= 0.7f - 1e-4f);
    CHECK(p.y <= 1.35f + 1e-4f);
    CHECK(p.z >= 0.35f - 1e-4f);
    CHECK(p.z <= 1.65f + 1e-4f);
}

TEST_CASE("a mesh with positions that are not numbers or far away is searched without failing")
{
    TriMesh mesh = test::gridBoxMesh({0, 0, 0}, {1, 1, 1}, 0.5f);
    mesh.positions[0] = glm::vec3(std::nanf(""), 0, 0);
    CHECK_FALSE(findSelfCrossing(mesh, kTolerance));
    // A corner 10 km away: the grid grows coarser instead of larger.
    mesh.positions[0] = glm::vec3(1e7f, 2e7f, 3e7f);
    CHECK_NOTHROW(findSelfCrossing(mesh, kTolerance));
    // A vertex of the top face pulled down 30 mm: its triangles leave through the bottom.
    TriMesh spiked = test::gridBoxMesh({0, 0, 0}, {1, 1, 1}, 0.5f);
    for (glm::vec3& p : spiked.positions) {
        if (p == glm::vec3(0.5f, 0.5f, 1.0f)) {
            p.z = -30.0f;
        }
    }
    const auto through = findSelfCrossing(spiked, kTolerance);
    REQUIRE(through.has_value());
    CHECK(through->point.z == doctest::Approx(0.0f).epsilon(1e-4));
    CHECK_FALSE(findSelfCrossing(TriMesh{}, kTolerance));
}
