// TriMesh basics and the shell checks, on meshes whose answers are known.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "mesh/mesh_topology.h"
#include "mesh/tri_mesh.h"
#include "support/synthetic_surfaces.h"
#include "support/test_meshes.h"

using namespace platefit;

TEST_CASE("a box is a closed outward shell of the right volume")
{
    const TriMesh box = test::boxMesh({0, 0, 0}, {2, 3, 4});
    const ShellCheck check = checkShell(box);
    CHECK(check.closedOutward());
    CHECK(check.edges == 18);
    CHECK(check.components == 1);
    CHECK(check.eulerCharacteristic == 2);
    CHECK(check.volume == doctest::Approx(24.0));
    const Box bounds = boundingBox(box);
    CHECK(bounds.diagonal() == doctest::Approx(std::sqrt(29.0)));
}

TEST_CASE("flipping one triangle or removing one is detected")
{
    TriMesh box = test::boxMesh({0, 0, 0}, {1, 1, 1});
    std::swap(box.triangles[0].y, box.triangles[0].z);
    CHECK(checkShell(box).misorientedEdges == 3);
    CHECK_FALSE(checkShell(box).closedManifold());
    box.triangles.erase(box.triangles.begin());
    CHECK(checkShell(box).boundaryEdges == 3);
}

TEST_CASE("an inside-out box has negative volume")
{
    TriMesh box = test::boxMesh({0, 0, 0}, {1, 1, 1});
    for (glm::uvec3& t : box.triangles) {
        std::swap(t.y, t.z);
    }
    CHECK(checkShell(box).closedManifold());
    CHECK_FALSE(checkShell(box).closedOutward());
}

TEST_CASE("welding merges repeated corners, and degenerate triangles go")
{
    TriMesh box = test::boxMesh({0, 0, 0}, {1, 1, 1});
    TriMesh soup;
    for (const glm::uvec3& t : box.triangles) {
        const auto base = static_cast<unsigned>(soup.positions.size());
        soup.positions.push_back(box.positions[t.x]);
        soup.positions.push_back(box.positions[t.y]);
        soup.positions.push_back(box.positions[t.z]);
        soup.triangles.push_back({base, base + 1, base + 2});
    }
    soup.triangles.push_back({0, 0, 1});
    CHECK(weldIdenticalPositions(soup) == 36 - 8);
    CHECK(soup.positions.size() == 8);
    CHECK(removeDegenerateTriangles(soup, {boundingBox(soup)}) == 1);
    CHECK(checkShell(soup).closedOutward());
}

TEST_CASE("vertex normals of a box corner point outward along the diagonal")
{
    TriMesh box = test::boxMesh({-1, -1, -1}, {1, 1, 1});
    computeVertexNormals(box);
    REQUIRE(box.normals.size() == 8);
    for (std::size_t i = 0; i < 8; ++i) {
        const glm::vec3 expected = glm::normalize(box.positions[i]);
        CHECK(glm::dot(box.normals[i], expected) > 0.9f);
        CHECK(glm::length(box.normals[i]) == doctest::Approx(1.0f));
    }
}

TEST_CASE("the bounding box holds the positions triangles use, or all of them when there are none")
{
    TriMesh mesh;
    mesh.positions = {{0, 0, 0}, {1, 0, 0}, {500, 500, 500}, {0, 2, 3}};
    mesh.triangles = {{0, 1, 3}};
    const Box used = boundingBox(mesh);
    CHECK(used.min == glm::vec3(0, 0, 0));
    CHECK(used.max == glm::vec3(1, 2, 3));
    mesh.triangles.clear();
    const Box all = boundingBox(mesh);
    CHECK(all.max == glm::vec3(500, 500, 500));
    CHECK(boundingBox(TriMesh{}).diagonal() == 0.0f);
}

TEST_CASE(
    "on a mesh large enough to be split between threads, bounds, normals and clean-up agree with one pass")
{
    // 327,680 triangles, in an order that sends every share's triangles to
    // every share's vertices, and one far position no triangle uses.
    TriMesh sphere = test::sphereMesh(50.0f, 7);
    std::shuffle(sphere.triangles.begin(), sphere.triangles.end(), std::mt19937(7));
    sphere.positions.push_back({900.0f, 0.0f, 0.0f});

    const Box bounds = boundingBox(sphere);
    CHECK(bounds.min.x == doctest::Approx(-50.0f));
    CHECK(bounds.max.x == doctest::Approx(50.0f)); // not 900
    CHECK(bounds.diagonal() == doctest::Approx(std::sqrt(3.0f) * 100.0f).epsilon(0.01));

    computeVertexNormals(sphere);
    CHECK(test::normalsNotAreaWeighted(sphere) == 0);
    std::size_t inward = 0;
    for (std::size_t v = 0; v + 1 < sphere.positions.size(); ++v) {
        inward += glm::dot(sphere.normals[v], glm::normalize(sphere.positions[v])) < 0.999f;
    }
    CHECK(inward == 0);
    CHECK(sphere.normals.back() == glm::vec3(0.0f, 0.0f, 1.0f)); // the unused position

    // Every 1000th triangle gets a repeated corner and a needle (three points on a line) after it.
    TriMesh dirty = sphere;
    dirty.triangles.clear();
    const auto needleBase = static_cast<std::uint32_t>(dirty.positions.size());
    dirty.positions.insert(dirty.positions.end(), {{0, 0, 0}, {1, 1, 1}, {2, 2, 2}});
    std::size_t added = 0;
    for (std::size_t t = 0; t < sphere.triangles.size(); ++t) {
        dirty.triangles.push_back(sphere.triangles[t]);
        if (t % 1000 == 0) {
            const glm::uvec3 tri = sphere.triangles[t];
            dirty.triangles.push_back({tri.x, tri.y, tri.x});
            dirty.triangles.push_back({needleBase, needleBase + 1, needleBase + 2});
            added += 2;
        }
    }
    TriMesh trusted = dirty;
    // An extent whose shortest area vector is above the limit says there is
    // nothing to remove, and is believed; the welded dirty mesh's is not above.
    const float limit = 1e-12f * bounds.diagonal() * bounds.diagonal();
    CHECK(removeDegenerateTriangles(trusted, {bounds, 2.0f * limit}) == 0);
    CHECK(trusted.triangles == dirty.triangles);
    CHECK(weld(dirty).extent.smallestDoubleArea <= limit);
    CHECK(removeDegenerateTriangles(dirty, {boundingBox(dirty)}) == added);
    CHECK(dirty.triangles == sphere.triangles); // the others kept, in their order
}
