// Marching cubes on volumes built in memory: balls, shells, borders, mirrored
// frames, voxel steps, threads, and random noise that exercises every case.
#include <doctest/doctest.h>

#include <algorithm>
#include <array>
#include <random>
#include <tuple>
#include <vector>

#include "mesh/mesh_topology.h"
#include "support/synthetic_volumes.h"
#include "support/volume_writers.h"
#include "surface_checks.h"
#include "volume/isosurface.h"

using namespace platefit;

namespace {

const glm::vec3 centre(25.3f, 24.6f, 25.1f);

Volume ball(float radius, glm::vec3 spacing = glm::vec3(1.0f))
{
    return test::sampleVolume(glm::ivec3(51), spacing, glm::vec3(0.0f), glm::mat3(1.0f),
                              test::ballField(centre, radius));
}

} // namespace

TEST_CASE("a ball becomes one closed outward sphere within half a voxel")
{
    const float radius = 18.0f;
    const Isosurface s = extractIsosurface(ball(radius), {});
    const ShellCheck check = checkShell(s.mesh);
    CHECK(check.closedOutward());
    CHECK(check.components == 1);
    CHECK(check.eulerCharacteristic == 2); // genus 0
    CHECK(s.pieces == 1);
    CHECK(s.trianglesExtracted == s.mesh.triangles.size());
    CHECK(test::worstSphereDistance(s.mesh, centre, {radius}) < 0.5f);
    CHECK(check.volume == doctest::Approx(test::ballVolume(radius)).epsilon(0.03));
    REQUIRE(s.mesh.normals.size() == s.mesh.positions.size());
    CHECK(test::radialNormalFraction(s.mesh, centre, 1.0f) > 0.99f);
}

TEST_CASE("a shell gives two closed pieces with all pieces kept, the outer one by default")
{
    const Volume shell = test::sampleVolume(glm::ivec3(51), glm::vec3(1.0f), glm::vec3(0.0f), glm::mat3(1.0f),
                                            test::shellField(centre, 10.0f, 20.0f));
    const Isosurface all = extractIsosurface(shell, {0.0f, 1, false});
    const ShellCheck check = checkShell(all.mesh);
    CHECK(check.closedOutward());
    CHECK(check.components == 2);
    CHECK(check.eulerCharacteristic == 4);
    CHECK(test::worstSphereDistance(all.mesh, centre, {10.0f, 20.0f}) < 0.5f);
    CHECK(check.volume == doctest::Approx(test::ballVolume(20.0f) - test::ballVolume(10.0f)).epsilon(0.03));

    const Isosurface largest = extractIsosurface(shell, {});
    CHECK(largest.pieces == 2);
    CHECK(largest.piecesDropped == 1);
    CHECK(largest.trianglesExtracted == all.mesh.triangles.size());
    CHECK(largest.mesh.triangles.size() < all.mesh.triangles.size());
    const ShellCheck outer = checkShell(largest.mesh);
    CHECK(outer.closedOutward());
    CHECK(outer.components == 1);
    CHECK(test::worstSphereDistance(largest.mesh, centre, {20.0f}) < 0.5f);
}

TEST_CASE("bone cut by the volume's border is closed half a voxel outside it")
{
    const Volume cut = test::sampleVolume(glm::ivec3(30), glm::vec3(1.0f), glm::vec3(0.0f), glm::mat3(1.0f),
                                          test::ballField(glm::vec3(0.0f, 14.5f, 14.5f), 12.0f));
    const Isosurface s = extractIsosurface(cut, {});
    const ShellCheck check = checkShell(s.mesh);
    CHECK(check.closedOutward());
    CHECK(check.eulerCharacteristic == 2);
    CHECK(boundingBox(s.mesh).min.x == doctest::Approx(-0.5f));
}

TEST_CASE("a mirrored, anisotropic frame still gives outward triangles in world space")
{
    Volume v = ball(15.0f, glm::vec3(0.8f, 1.1f, 1.4f));
    v.direction = glm::mat3(glm::vec3(-1, 0, 0), glm::vec3(0, 1, 0), glm::vec3(0, 0, 1));
    const glm::vec3 mirrored = v.toWorld(glm::vec3(25.0f));
    v = test::sampleVolume(v.dims, v.spacing, v.origin, v.direction, test::ballField(mirrored, 15.0f));
    const Isosurface s = extractIsosurface(v, {});
    const ShellCheck check = checkShell(s.mesh);
    CHECK(check.closedOutward());
    CHECK(test::worstSphereDistance(s.mesh, mirrored, {15.0f}) < 0.7f);
    CHECK(test::radialNormalFraction(s.mesh, mirrored, 1.0f) > 0.99f);
}

TEST_CASE("a voxel step of 2 gives a coarser closed surface of about the same volume")
{
    const Volume v = ball(18.0f);
    const Isosurface full = extractIsosurface(v, {});
    const Isosurface coarse = extractIsosurface(v, {0.0f, 2});
    const ShellCheck check = checkShell(coarse.mesh);
    CHECK(check.closedOutward());
    CHECK(check.eulerCharacteristic == 2);
    CHECK(coarse.mesh.triangles.size() * 3 < full.mesh.triangles.size());
    CHECK(check.volume == doctest::Approx(test::ballVolume(18.0f)).epsilon(0.05));
    CHECK(test::worstSphereDistance(coarse.mesh, centre, {18.0f}) < 1.0f);
}

namespace {

// The triangles as their corners' positions, each starting at its smallest
// corner (a rotation keeps the winding), sorted: the same surface whatever the
// vertices' numbering.
std::vector<std::array<glm::vec3, 3>> trianglesByPosition(const TriMesh& mesh)
{
    const auto less = [](const glm::vec3& a, const glm::vec3& b) {
        return std::tie(a.x, a.y, a.z) < std::tie(b.x, b.y, b.z);
    };
    std::vector<std::array<glm::vec3, 3>> out;
    for (const glm::uvec3& t : mesh.triangles) {
        std::array<glm::vec3, 3> c{mesh.positions[t.x], mesh.positions[t.y], mesh.positions[t.z]};
        while (less(c[1], c[0]) || less(c[2], c[0])) {
            c = {c[1], c[2], c[0]};
        }
        out.push_back(c);
    }
    std::sort(out.begin(), out.end(), [&](const auto& a, const auto& b) {
        return std::lexicographical_compare(a.begin(), a.end(), b.begin(), b.end(), less);
    });
    return out;
}

} // namespace

TEST_CASE("slabs on several threads join into the same surface as one thread")
{
    // A hollow shell (two pieces: the outer and the inner wall) and a separate ball
    // below it: pieces meet across every slab boundary.
    const glm::vec3 centre(30.0f, 30.0f, 40.0f);
    const auto shell = test::shellField(centre, 10.0f, 18.0f);
    const auto speck = test::ballField(glm::vec3(30.0f, 30.0f, 10.0f), 5.0f);
    const Volume v =
        test::sampleVolume(glm::ivec3(61, 61, 64), glm::vec3(1.0f), glm::vec3(0.0f), glm::mat3(1.0f),
                           [&](glm::vec3 p) { return std::max(shell(p), speck(p)); });
    for (bool largest : {true, false}) {
        INFO("keep the largest piece: " << largest);
        const Isosurface one = extractIsosurface(v, {0.0f, 1, largest, 1});
        CHECK(one.pieces == (largest ? 3u : 0u));
        for (int threads : {2, 3, 7}) {
            INFO(threads << " threads");
            const Isosurface many = extractIsosurface(v, {0.0f, 1, largest, threads});
            CHECK(many.pieces == one.pieces);
            CHECK(many.piecesDropped == one.piecesDropped);
            CHECK(many.trianglesExtracted == one.trianglesExtracted);
            CHECK(many.mesh.positions.size() == one.mesh.positions.size());
            CHECK(trianglesByPosition(many.mesh) == trianglesByPosition(one.mesh));
            const ShellCheck check = checkShell(many.mesh);
            CHECK(check.closedOutward());
            CHECK(check.components == (largest ? 1u : 3u));
        }
    }
}

TEST_CASE("random noise exercises every cell case and stays a closed 2-manifold")
{
    std::mt19937 random(7);
    std::uniform_real_distribution<float> noise(-1.0f, 1.0f);
    Volume v = test::sampleVolume(glm::ivec3(24, 20, 22), glm::vec3(1.0f), glm::vec3(0.0f), glm::mat3(1.0f),
                                  [&](glm::vec3) { return noise(random); });
    const Isosurface s = extractIsosurface(v, {0.0f, 1, false, 2});
    const ShellCheck check = checkShell(s.mesh);
    CHECK(s.mesh.triangles.size() > 10000);
    CHECK(check.boundaryEdges == 0);
    CHECK(check.nonManifoldEdges == 0);
    CHECK(check.misorientedEdges == 0);
    CHECK(check.volume > 0.0);
}

TEST_CASE("a threshold above every value gives an empty surface")
{
    const Isosurface s = extractIsosurface(ball(10.0f), {1000.0f});
    CHECK(s.mesh.empty());
    CHECK(s.pieces == 0);
}
