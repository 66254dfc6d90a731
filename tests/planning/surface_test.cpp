// Tests of the synthetic surfaces (the shapes every room tests against) and of
// Surface: picks, casts and closest points against analytic answers.
#include <doctest/doctest.h>

#include <cmath>

#include "geometry/mesh_topology.h"
#include "support/synthetic_surfaces.h"

using namespace platefit;

namespace {

constexpr double kPi = 3.14159265358979;

// Every triangle's plane passes no nearer to the origin than this.
float nearestFacetPlane(const TriMesh& mesh)
{
    float nearest = std::numeric_limits<float>::infinity();
    for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
        const glm::vec3 n = glm::normalize(triangleAreaNormal(mesh, t));
        nearest = std::min(nearest, glm::dot(n, mesh.positions[mesh.triangles[t].x]));
    }
    return nearest;
}

} // namespace

TEST_CASE("synthetic sphere: closed, outward, vertices on r, facets within 0.005 mm")
{
    const TriMesh mesh = test::sphereMesh();
    const ShellCheck shell = checkShell(mesh);
    CHECK(shell.closedOutward());
    CHECK(shell.components == 1);
    CHECK(shell.eulerCharacteristic == 2);
    CHECK(mesh.triangles.size() == 81920);
    for (const auto& p : mesh.positions) {
        REQUIRE(glm::length(p) == doctest::Approx(50.0f).epsilon(1e-5));
    }
    CHECK(nearestFacetPlane(mesh) > 50.0f - 0.005f);
    CHECK(shell.volume == doctest::Approx(4.0 / 3.0 * kPi * 50.0 * 50.0 * 50.0).epsilon(1e-3));
    for (std::size_t i = 0; i < mesh.positions.size(); i += 97) {
        CHECK(glm::dot(mesh.normals[i], glm::normalize(mesh.positions[i])) > 0.9999f);
    }
}

TEST_CASE("synthetic cylinder: closed, outward, along any axis")
{
    const glm::vec3 axis = glm::normalize(glm::vec3(1.0f, 2.0f, 0.5f));
    const TriMesh mesh = test::cylinderMesh(axis, 30.0f, 120.0f, 256);
    const ShellCheck shell = checkShell(mesh);
    CHECK(shell.closedOutward());
    CHECK(shell.eulerCharacteristic == 2);
    const double area = 256 * 0.5 * 30.0 * 30.0 * std::sin(2.0 * kPi / 256);
    CHECK(shell.volume == doctest::Approx(area * 120.0).epsilon(1e-4));
    int sideVertices = 0;
    for (std::size_t i = 0; i < mesh.positions.size(); ++i) {
        const glm::vec3 p = mesh.positions[i];
        const glm::vec3 radial = p - glm::dot(p, axis) * axis;
        if (std::abs(std::abs(glm::dot(p, axis)) - 60.0f) > 0.5f) {
            ++sideVertices;
            REQUIRE(glm::length(radial) == doctest::Approx(30.0f).epsilon(1e-5));
            REQUIRE(glm::dot(mesh.normals[i], glm::normalize(radial)) > 0.9999f);
        }
    }
    CHECK(sideVertices > 0);
}

TEST_CASE("synthetic box edge and grid box: closed, outward, analytic volume")
{
    const ShellCheck edge = checkShell(test::boxEdgeMesh());
    CHECK(edge.closedOutward());
    CHECK(edge.components == 1);
    CHECK(edge.volume == doctest::Approx(60.0 * 60.0 * 40.0).epsilon(1e-5));
    const ShellCheck box = checkShell(test::gridBoxMesh({1, 2, 3}, {4, 8, 9}, 0.5f));
    CHECK(box.closedOutward());
    CHECK(box.volume == doctest::Approx(3.0 * 6.0 * 6.0).epsilon(1e-5));
}

TEST_CASE("synthetic open sheets: consistent, one component, normals as documented")
{
    struct Sheet {
        const char* name;
        TriMesh mesh;
        int holes; // boundary loops beyond the outer one
    };
    Sheet sheets[] = {{"plane", test::planeMesh(), 0},
                      {"plane with hole", test::planeWithHoleMesh(), 1},
                      {"sine wave", test::sineWaveMesh(), 0},
                      {"concave corner", test::concaveCornerMesh(), 0}};
    for (const auto& sheet : sheets) {
        CAPTURE(sheet.name);
        const ShellCheck shell = checkShell(sheet.mesh);
        CHECK(shell.boundaryEdges > 0);
        CHECK(shell.nonManifoldEdges == 0);
        CHECK(shell.misorientedEdges == 0);
        CHECK(shell.components == 1);
        CHECK(shell.eulerCharacteristic == 1 - sheet.holes); // a disc, or an annulus
    }
    const TriMesh plane = test::planeMesh(100.0f, 1.0f);
    CHECK(plane.triangles.size() == 2 * 100 * 100);
    for (const auto& n : plane.normals) {
        REQUIRE(n.z == doctest::Approx(1.0f));
    }
    const TriMesh holed = test::planeWithHoleMesh(100.0f, 5.0f, 1.0f);
    CHECK(holed.triangles.size() == 2 * (100 * 100 - 10 * 10));
    const TriMesh corner = test::concaveCornerMesh();
    for (std::size_t i = 0; i < corner.positions.size(); ++i) {
        const glm::vec3 p = corner.positions[i];
        if (p.x < -1.5f) {
            REQUIRE(corner.normals[i].z == doctest::Approx(1.0f));
        } else if (p.z > 1.5f) {
            REQUIRE(corner.normals[i].x == doctest::Approx(-1.0f));
        }
    }
    const TriMesh sine = test::sineWaveMesh(5.0f, 40.0f, 100.0f, 0.5f);
    for (std::size_t i = 0; i < sine.positions.size(); i += 37) {
        const glm::vec3 p = sine.positions[i];
        REQUIRE(p.z == doctest::Approx(5.0 * std::sin(2.0 * kPi * p.x / 40.0)).epsilon(1e-4));
        CHECK(sine.normals[i].z > 0.0f);
    }
}
