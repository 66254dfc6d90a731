// Midpoint subdivision keeps the surface: four times the triangles, the same
// area, the same closed shell and volume.
#include <doctest/doctest.h>

#include <cmath>

#include "mesh/mesh_topology.h"
#include "mesh/subdivide.h"
#include "support/test_meshes.h"

using namespace platefit;

namespace {

double area(const TriMesh& mesh)
{
    double sum = 0.0;
    for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
        sum += 0.5 * glm::length(triangleAreaNormal(mesh, t));
    }
    return sum;
}

} // namespace

TEST_CASE("subdividing a box twice: 16 times the triangles, same area, still closed")
{
    const TriMesh box = test::boxMesh({0, 0, 0}, {2, 3, 4});
    const TriMesh fine = subdivideMidpoint(box, 2);
    CHECK(fine.triangles.size() == box.triangles.size() * 16);
    CHECK(area(fine) == doctest::Approx(2.0 * (6 + 8 + 12)).epsilon(1e-6));
    const ShellCheck check = checkShell(fine);
    CHECK(check.closedOutward());
    CHECK(check.components == 1);
    CHECK(check.eulerCharacteristic == 2);
    CHECK(check.volume == doctest::Approx(24.0).epsilon(1e-6));
    // Each face of 2 triangles becomes a 5 x 5 grid of vertices: 6 * 25 minus shared edges and corners.
    CHECK(fine.positions.size() == 98);
}

TEST_CASE("every new vertex is the midpoint of an edge of the mesh before")
{
    TriMesh triangle;
    triangle.positions = {{0, 0, 0}, {4, 0, 0}, {0, 2, 0}};
    triangle.triangles = {{0, 1, 2}};
    const TriMesh once = subdivideMidpoint(triangle, 1);
    REQUIRE(once.positions.size() == 6);
    CHECK(once.positions[3] == glm::vec3(2, 0, 0));
    CHECK(once.positions[4] == glm::vec3(2, 1, 0));
    CHECK(once.positions[5] == glm::vec3(0, 1, 0));
    for (std::size_t t = 0; t < once.triangles.size(); ++t) {
        // All four keep the orientation (+Z) and a quarter of the area.
        const glm::vec3 n = triangleAreaNormal(once, t);
        CHECK(n.z == doctest::Approx(2.0f));
    }
    CHECK(subdivideMidpoint(triangle, 0).triangles.size() == 1);
}
