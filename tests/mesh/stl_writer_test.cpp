// StlFileWriter: meshes added one at a time make one STL of all their triangles
// (the binary count written at the end), nothing appears before commit, and a
// file long enough to be flushed while it is written reads back exactly.
#include <doctest/doctest.h>

#include <cstdint>
#include <cstring>
#include <stdexcept>

#include "core/file_io.h"
#include "mesh/mesh_io.h"
#include "support/stl_bytes.h"
#include "support/test_files.h"
#include "support/test_meshes.h"

using namespace platefit;
using test::Corners;
using test::cornersOf;

namespace {

std::uint32_t declaredCount(const std::filesystem::path& path)
{
    const std::string bytes = readWholeFile(path).value();
    REQUIRE(bytes.size() >= 84);
    std::uint32_t count = 0;
    std::memcpy(&count, bytes.data() + 80, 4);
    return count;
}

} // namespace

TEST_CASE("meshes added to an STL writer one at a time: one STL of their triangles in order")
{
    const auto dir = test::scratchDir("stl_writer_added");
    const TriMesh box = test::boxMesh({0.0f, 0.0f, 0.0f}, {1.0f, 2.0f, 3.0f});
    const TriMesh soup = test::randomSoup(30);
    std::vector<Corners> expected = cornersOf(box);
    const std::vector<Corners> soupCorners = cornersOf(soup);
    expected.insert(expected.end(), soupCorners.begin(), soupCorners.end());
    expected.insert(expected.end(), expected.begin(), expected.begin() + 12); // the box again
    for (const StlFormat format : {StlFormat::Binary, StlFormat::Ascii}) {
        CAPTURE(int(format));
        const auto path = dir / (format == StlFormat::Binary ? "binary.stl" : "ascii.stl");
        auto writer = StlFileWriter::create(path, format);
        REQUIRE(writer.ok());
        for (const TriMesh* mesh : {&box, &soup, &box}) {
            REQUIRE(writer->add(*mesh).ok());
        }
        REQUIRE(writer->add(TriMesh{}).ok());
        CHECK(writer->triangles() == 12 + 30 + 12);
        CHECK_FALSE(std::filesystem::exists(path)); // not before commit
        REQUIRE(writer->commit().ok());
        const auto read = readStl(path);
        REQUIRE(read.ok());
        CHECK(cornersOf(*read) == expected);
    }
    CHECK(std::filesystem::file_size(dir / "binary.stl") == 84 + 50 * 54);
    CHECK(declaredCount(dir / "binary.stl") == 54);
}

TEST_CASE("an STL writer dropped before commit writes nothing, nor does a bad triangle")
{
    const auto dir = test::scratchDir("stl_writer_dropped");
    const auto path = dir / "plates.stl";
    {
        auto writer = StlFileWriter::create(path, StlFormat::Binary);
        REQUIRE(writer.ok());
        REQUIRE(writer->add(test::boxMesh({0, 0, 0}, {1, 1, 1})).ok());
    }
    CHECK_FALSE(std::filesystem::exists(path));

    TriMesh broken = test::boxMesh({0, 0, 0}, {1, 1, 1});
    broken.triangles.push_back({0, 1, 8}); // there are 8 vertices
    {
        auto writer = StlFileWriter::create(path, StlFormat::Binary);
        REQUIRE(writer.ok());
        CHECK_THROWS_AS((void)writer->add(broken), std::invalid_argument);
    }
    CHECK_THROWS_AS((void)writeStl(path, broken), std::invalid_argument);
    CHECK(std::filesystem::is_empty(dir));
}

TEST_CASE("a binary STL long enough to be flushed while it is written reads back exactly")
{
    // 300,000 triangles in three meshes: 15 MB, past the writer's background flush.
    const auto dir = test::scratchDir("stl_writer_long");
    const auto path = dir / "long.stl";
    const TriMesh soup = test::randomSoup(100000);
    auto writer = StlFileWriter::create(path, StlFormat::Binary);
    REQUIRE(writer.ok());
    std::vector<Corners> expected;
    for (int k = 0; k < 3; ++k) {
        REQUIRE(writer->add(soup).ok());
        const std::vector<Corners> corners = cornersOf(soup);
        expected.insert(expected.end(), corners.begin(), corners.end());
    }
    REQUIRE(writer->commit().ok());
    CHECK(std::filesystem::file_size(path) == 84 + 50 * 300000);
    CHECK(declaredCount(path) == 300000);
    const auto read = readStl(path);
    REQUIRE(read.ok());
    CHECK(cornersOf(*read) == expected);
}
