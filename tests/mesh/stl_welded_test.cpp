// An STL read welded: the file's corners on shared vertices, the normals and
// the extent, from a file large enough to be read in two shares and joined.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <vector>

#include "mesh/mesh_io.h"
#include "support/recorded_progress.h"
#include "support/stl_bytes.h"
#include "support/test_files.h"
#include "support/test_meshes.h"

using namespace platefit;
using test::Corners;
using test::cornersOf;

namespace {

// The welded normals are each vertex's normalized sum of its triangles' area
// vectors; the extent is the box of the finite corners and the shortest area
// vector of a triangle.
void checkNormalsAndExtent(const WeldedMesh& read, const std::vector<Corners>& soup)
{
    CHECK(test::normalsNotAreaWeighted(read.mesh) == 0);
    CHECK(read.extent.smallestDoubleArea == test::smallestDoubleArea(read.mesh));
    glm::vec3 low(std::numeric_limits<float>::max()), high(std::numeric_limits<float>::lowest());
    for (const Corners& t : soup) {
        if (std::isfinite(t[0].x)) {
            for (const glm::vec3& p : t) {
                low = glm::min(low, p);
                high = glm::max(high, p);
            }
        }
    }
    CHECK(read.extent.bounds.min == low);
    CHECK(read.extent.bounds.max == high);
}

// A 230 x 230 grid of quads as a soup (105 800 triangles: several read and
// weld blocks, and on two cores two shares welded at once and joined), a
// NaN triangle in the middle, and the corners a quad shares with the row
// before far from where that row used them.
constexpr int kCells = 230;

std::vector<Corners> gridSoup()
{
    const float nan = std::numeric_limits<float>::quiet_NaN();
    std::vector<Corners> soup;
    for (int i = 0; i < kCells; ++i) {
        for (int j = 0; j < kCells; ++j) {
            const glm::vec3 a(0.5f * i, 0.25f * j, 0.01f * (i ^ j)), b(0.5f * (i + 1), 0.25f * j, 0.0f),
                c(0.5f * (i + 1), 0.25f * (j + 1), 0.0f), d(0.5f * i, 0.25f * (j + 1), 0.0f);
            soup.push_back({a, b, c});
            soup.push_back({a, c, d});
        }
        if (i == kCells / 2) {
            soup.push_back({glm::vec3(nan, 0, 0), glm::vec3(1, 0, 0), glm::vec3(0, 1, 0)});
        }
    }
    return soup;
}

} // namespace

TEST_CASE("an STL read welded holds the file's corners on shared vertices, binary and ASCII")
{
    const auto dir = test::scratchDir("stl_welded");
    const std::vector<Corners> soup = gridSoup();
    const auto binary = dir / "grid.stl";
    test::writeBytes(binary, test::binaryStlBytes("grid", std::uint32_t(soup.size()), soup));
    std::string text = "solid grid\n";
    for (const Corners& t : soup) {
        text += "facet normal 0 0 0 outer loop";
        for (const glm::vec3& p : t) {
            char vertex[128];
            std::snprintf(vertex, sizeof vertex, " vertex %.9g %.9g %.9g", p.x, p.y, p.z);
            text += vertex;
        }
        text += " endloop endfacet\n";
    }
    const auto ascii = dir / "grid_ascii.stl";
    test::writeBytes(ascii, text + "endsolid grid\n");
    for (const auto& path : {binary, ascii}) {
        INFO(path.string());
        std::size_t nonFinite = 0;
        const auto read = readStlWelded(path, &nonFinite);
        REQUIRE(read.ok());
        const TriMesh& welded = read->mesh;
        CHECK(nonFinite == 1);
        auto expected = readStl(path);
        REQUIRE(expected.ok());
        CHECK(cornersOf(welded) == cornersOf(*expected));
        CHECK(weldIdenticalPositions(*expected) > 0);
        // The (kCells + 1)^2 grid points, and the corners a raised off the grid
        // (all but those with i == j) as points of their own.
        CHECK(welded.positions.size() == (kCells + 1) * (kCells + 1) + kCells * (kCells - 1));
        CHECK(welded.triangles == expected->triangles);
        CHECK(welded.positions == expected->positions);
        checkNormalsAndExtent(*read, soup);
    }
}

TEST_CASE("a binary STL read welded reports its triangles read, growing to its share of loading")
{
    const auto dir = test::scratchDir("stl_welded_progress");
    const std::vector<Corners> soup = gridSoup();
    const auto binary = dir / "grid.stl";
    test::writeBytes(binary, test::binaryStlBytes("grid", std::uint32_t(soup.size()), soup));
    test::RecordedProgress progress;
    const auto read = readStlWelded(binary, nullptr, &progress);
    REQUIRE(read.ok());
    const auto quiet = readStlWelded(binary);
    REQUIRE(quiet.ok());
    CHECK(read->mesh.triangles == quiet->mesh.triangles); // reporting changes nothing read
    // 105 801 triangles in blocks of 8192, in one or two shares: several reports.
    REQUIRE(progress.fractions.size() >= 6);
    for (std::size_t i = 0; i < progress.fractions.size(); ++i) {
        CHECK(progress.stages[i] == "loading");
        CHECK(progress.fractions[i] > 0.0);
        if (i > 0) {
            CHECK(progress.fractions[i] > progress.fractions[i - 1]);
        }
    }
    CHECK(progress.fractions.back() == doctest::Approx(kStlReadShare));
}
