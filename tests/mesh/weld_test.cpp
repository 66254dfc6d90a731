// Welding many vertices: the result must equal a plain reference weld (an
// ordered map from position bits to the first index), bit for bit.
#include <doctest/doctest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <map>
#include <random>

#include "mesh/detail/welder.h"
#include "mesh/tri_mesh.h"
#include "support/test_meshes.h"

using namespace platefit;

namespace {

using Bits = std::array<std::uint32_t, 3>;

Bits bitsOf(const glm::vec3& p)
{
    Bits bits;
    for (int k = 0; k < 3; ++k) {
        const float value = p[k] == 0.0f ? 0.0f : p[k]; // -0 is +0
        std::memcpy(&bits[k], &value, 4);
    }
    return bits;
}

// Positions numbered by first use in triangle order, each keeping the
// coordinates of that first use; unused positions dropped.
TriMesh referenceWeld(const TriMesh& mesh)
{
    std::map<Bits, std::uint32_t> index;
    TriMesh welded;
    for (const glm::uvec3& t : mesh.triangles) {
        glm::uvec3 out;
        for (int k = 0; k < 3; ++k) {
            const glm::vec3 p = mesh.positions[t[k]];
            const auto [it, inserted] =
                index.try_emplace(bitsOf(p), static_cast<std::uint32_t>(welded.positions.size()));
            if (inserted) {
                welded.positions.push_back(p);
            }
            out[k] = it->second;
        }
        welded.triangles.push_back(out);
    }
    return welded;
}

bool sameBits(const std::vector<glm::vec3>& a, const std::vector<glm::vec3>& b)
{
    return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(glm::vec3)) == 0;
}

// count positions drawn from a grid of distinct points (few repeats when the
// grid is large), some zeros negative, used by random triangles that share
// indices and leave some positions unused.
TriMesh randomMesh(std::size_t count, int gridSize, unsigned seed)
{
    std::mt19937 random(seed);
    std::uniform_int_distribution<int> cell(-gridSize, gridSize);
    std::uniform_int_distribution<int> sign(0, 3);
    TriMesh mesh;
    for (std::size_t i = 0; i < count; ++i) {
        glm::vec3 p(0.37f * cell(random), 1.5f * cell(random), 0.01f * cell(random));
        for (int k = 0; k < 3; ++k) {
            if (p[k] == 0.0f && sign(random) == 0) {
                p[k] = -0.0f;
            }
        }
        mesh.positions.push_back(p);
    }
    std::uniform_int_distribution<std::uint32_t> used(0, static_cast<std::uint32_t>(count * 9 / 10));
    for (std::size_t t = 0; t < count / 2; ++t) {
        mesh.triangles.push_back({used(random), used(random), used(random)});
    }
    return mesh;
}

} // namespace

TEST_CASE("welding many positions equals the reference weld")
{
    struct Case {
        const char* name;
        std::size_t count;
        int gridSize;
    };
    // Few distinct positions; about as many distinct as in an STL soup; nearly all distinct (the table must
    // grow).
    for (const Case& c :
         {Case{"few", 200000, 3}, Case{"soup-like", 300000, 20}, Case{"distinct", 300000, 2000}}) {
        INFO(c.name);
        TriMesh mesh = randomMesh(c.count, c.gridSize, 7);
        const TriMesh expected = referenceWeld(mesh);
        const std::size_t removed = weldIdenticalPositions(mesh);
        CHECK(removed == c.count - expected.positions.size());
        CHECK(mesh.triangles == expected.triangles);
        CHECK(sameBits(mesh.positions, expected.positions));
        // Random triangles: the normals are only checked to be unit length.
        REQUIRE(mesh.normals.size() == mesh.positions.size());
        std::size_t notUnit = 0;
        for (const glm::vec3& n : mesh.normals) {
            notUnit += std::abs(glm::length(n) - 1.0f) > 1e-5f;
        }
        CHECK(notUnit == 0);
    }
}

TEST_CASE("welding an STL-like soup keeps one position per distinct corner")
{
    // A grid of quads as a soup: 2 triangles per cell, every corner repeated.
    constexpr int kCells = 300;
    TriMesh soup;
    for (int i = 0; i < kCells; ++i) {
        for (int j = 0; j < kCells; ++j) {
            const glm::vec3 a(i, j, 0), b(i + 1, j, 0), c(i + 1, j + 1, 0), d(i, j + 1, 0);
            for (const glm::vec3& p : {a, b, c, a, c, d}) {
                soup.positions.push_back(p);
            }
            const auto base = static_cast<std::uint32_t>(soup.positions.size() - 6);
            soup.triangles.push_back({base, base + 1, base + 2});
            soup.triangles.push_back({base + 3, base + 4, base + 5});
        }
    }
    const TriMesh expected = referenceWeld(soup);
    const std::size_t removed = weldIdenticalPositions(soup);
    CHECK(soup.positions.size() == (kCells + 1) * (kCells + 1));
    CHECK(removed == 6 * kCells * kCells - (kCells + 1) * (kCells + 1));
    CHECK(soup.triangles == expected.triangles);
    CHECK(sameBits(soup.positions, expected.positions));
    // A flat grid, counter-clockwise seen from +Z: every normal is +Z.
    REQUIRE(soup.normals.size() == soup.positions.size());
    CHECK(std::all_of(soup.normals.begin(), soup.normals.end(),
                      [](const glm::vec3& n) { return n == glm::vec3(0.0f, 0.0f, 1.0f); }));
}

TEST_CASE("three welders joined in order weld as one welder given all their corners")
{
    // A bumpy 400 x 400 grid as a soup, its triangles shuffled: each third
    // uses most vertices, some first used by the second third and used again
    // by the last (found in a later share's table, not the first's).
    constexpr int kCells = 400;
    const auto height = [](int i, int j) { return 3.0f * std::sin(0.05f * i) * std::cos(0.07f * j); };
    std::vector<std::array<glm::vec3, 3>> triangles;
    for (int i = 0; i < kCells; ++i) {
        for (int j = 0; j < kCells; ++j) {
            const glm::vec3 a(i, j, height(i, j)), b(i + 1, j, height(i + 1, j)),
                c(i + 1, j + 1, height(i + 1, j + 1)), d(i, j + 1, height(i, j + 1));
            triangles.push_back({a, b, c});
            triangles.push_back({a, c, d});
        }
    }
    std::shuffle(triangles.begin(), triangles.end(), std::mt19937(11));
    TriMesh soup;
    for (const auto& corners : triangles) {
        const auto base = static_cast<std::uint32_t>(soup.positions.size());
        soup.positions.insert(soup.positions.end(), corners.begin(), corners.end());
        soup.triangles.push_back({base, base + 1, base + 2});
    }
    const std::size_t third = triangles.size() / 3;
    const std::size_t starts[] = {0, third, 2 * third, triangles.size()};
    std::vector<Welder> welders;
    welders.emplace_back(third, triangles.size() - third);
    welders.emplace_back(third);
    welders.emplace_back(triangles.size() - 2 * third);
    for (std::size_t share = 0; share < 3; ++share) {
        for (std::size_t t = starts[share]; t < starts[share + 1]; ++t) {
            welders[share].add(triangles[t][0], triangles[t][1], triangles[t][2]);
        }
    }
    const WeldedMesh joined = Welder::finishInOrder(std::move(welders));
    const TriMesh expected = referenceWeld(soup);
    CHECK(joined.mesh.positions.size() == (kCells + 1) * (kCells + 1));
    CHECK(joined.mesh.triangles == expected.triangles);
    CHECK(sameBits(joined.mesh.positions, expected.positions));

    CHECK(test::normalsNotAreaWeighted(joined.mesh) == 0);
    CHECK(joined.extent.smallestDoubleArea == test::smallestDoubleArea(joined.mesh));
    CHECK(joined.extent.bounds.min.x == 0.0f);
    CHECK(joined.extent.bounds.max.x == float(kCells));
    CHECK(joined.extent.bounds.max.y == float(kCells));
    float low = 0.0f, high = 0.0f;
    for (const glm::vec3& p : soup.positions) {
        low = std::min(low, p.z);
        high = std::max(high, p.z);
    }
    CHECK(joined.extent.bounds.min.z == low);
    CHECK(joined.extent.bounds.max.z == high);
}
