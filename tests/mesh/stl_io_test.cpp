// STL reading and writing: exact round trips, format detection by content,
// tolerant ASCII parsing, and a clear message for every kind of broken file.
#include <doctest/doctest.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>

#include "core/file_io.h"
#include "mesh/mesh_io.h"
#include "support/stl_bytes.h"
#include "support/test_files.h"
#include "support/test_meshes.h"

using namespace platefit;
using test::Corners;
using test::cornersOf;

namespace {

std::string errorOf(const Expected<TriMesh>& result)
{
    REQUIRE_FALSE(result.ok());
    return result.error();
}

const Corners kTriangleA{glm::vec3(0, 0, 0), glm::vec3(1, 0, 0), glm::vec3(0, 1, 0)};
const Corners kTriangleB{glm::vec3(0, 0, 1), glm::vec3(2, 0, 1), glm::vec3(0, 3, 1)};

} // namespace

TEST_CASE("binary STL: write then read gives the same triangles and unit facet normals")
{
    const auto dir = test::scratchDir("stl_binary_round_trip");
    const TriMesh box = test::boxMesh({-1.5f, 0.25f, 3.0f}, {7.0f, 9.125f, 11.0f});
    const auto path = dir / "box.stl";
    REQUIRE(writeStl(path, box).ok());
    CHECK(std::filesystem::file_size(path) == 84 + 50 * 12);
    CHECK_FALSE(std::filesystem::exists(dir / "box.stl.partial"));

    const auto bytes = readWholeFile(path);
    REQUIRE(bytes.ok());
    CHECK(bytes->rfind("solid", 0) == std::string::npos);
    float normal[3];
    std::memcpy(normal, bytes->data() + 84, 12);
    const glm::vec3 expected = glm::normalize(triangleAreaNormal(box, 0));
    CHECK(normal[0] == doctest::Approx(expected.x));
    CHECK(normal[1] == doctest::Approx(expected.y));
    CHECK(normal[2] == doctest::Approx(expected.z));

    std::size_t nonFinite = 99;
    const auto read = readStl(path, &nonFinite);
    REQUIRE(read.ok());
    CHECK(nonFinite == 0);
    CHECK(cornersOf(*read) == cornersOf(box));
}

TEST_CASE("ASCII STL: write then read gives bit-identical coordinates")
{
    const auto dir = test::scratchDir("stl_ascii_round_trip");
    const TriMesh soup = test::randomSoup(200);
    const auto path = dir / "soup.stl";
    REQUIRE(writeStl(path, soup, StlFormat::Ascii).ok());
    const auto bytes = readWholeFile(path);
    REQUIRE(bytes.ok());
    CHECK(bytes->rfind("solid", 0) == 0);
    const auto read = readStl(path);
    REQUIRE(read.ok());
    CHECK(cornersOf(*read) == cornersOf(soup));
}

TEST_CASE("several meshes written as one STL: their triangles one after another, binary and ASCII")
{
    const auto dir = test::scratchDir("stl_several_meshes");
    const TriMesh box = test::boxMesh({0.0f, 0.0f, 0.0f}, {1.0f, 2.0f, 3.0f});
    const TriMesh soup = test::randomSoup(30);
    const TriMesh empty;
    const TriMesh* const meshes[] = {&box, &empty, &soup};
    std::vector<Corners> expected = cornersOf(box);
    const std::vector<Corners> soupCorners = cornersOf(soup);
    expected.insert(expected.end(), soupCorners.begin(), soupCorners.end());
    for (const StlFormat format : {StlFormat::Binary, StlFormat::Ascii}) {
        const auto path = dir / (format == StlFormat::Binary ? "binary.stl" : "ascii.stl");
        REQUIRE(writeStl(path, meshes, format).ok());
        const auto read = readStl(path);
        REQUIRE(read.ok());
        CHECK(read->triangles.size() == 12 + 30);
        CHECK(cornersOf(*read) == expected);
    }
    CHECK(std::filesystem::file_size(dir / "binary.stl") == 84 + 50 * (12 + 30));
}

TEST_CASE("writing replaces an existing file and fails cleanly into a missing folder")
{
    const auto dir = test::scratchDir("stl_write_errors");
    const auto path = dir / "plate.stl";
    test::writeBytes(path, "old contents");
    REQUIRE(writeStl(path, test::boxMesh({0, 0, 0}, {1, 1, 1})).ok());
    CHECK(std::filesystem::file_size(path) == 84 + 50 * 12);

    const auto missing = dir / "no_such_folder" / "plate.stl";
    const Status status = writeStl(missing, test::boxMesh({0, 0, 0}, {1, 1, 1}));
    REQUIRE_FALSE(status.ok());
    CHECK(status.error().find("cannot write '" + missing.string() + "'") != std::string::npos);
    CHECK(status.error().find("No such file") != std::string::npos);
    CHECK_FALSE(std::filesystem::exists(missing));
}

TEST_CASE("a binary STL whose header starts with 'solid' is read as binary, padded or not")
{
    const auto dir = test::scratchDir("stl_solid_header");
    const auto path = dir / "solid_header.stl";
    test::writeBytes(path,
                     test::binaryStlBytes("solid exported by a CAD program", 2, {kTriangleA, kTriangleB}));
    const auto read = readStl(path);
    REQUIRE(read.ok());
    CHECK(cornersOf(*read) == std::vector<Corners>{kTriangleA, kTriangleB});

    // Some exporters pad the file after the last triangle.
    const auto padded = dir / "padded.stl";
    test::writeBytes(padded, test::binaryStlBytes("solid padded", 1, {kTriangleB}) + std::string(7, '\0'));
    const auto readPadded = readStl(padded);
    REQUIRE(readPadded.ok());
    CHECK(cornersOf(*readPadded) == std::vector<Corners>{kTriangleB});
}

TEST_CASE("ASCII STL: any whitespace, any case, scientific notation, several solids")
{
    const auto dir = test::scratchDir("stl_ascii_variants");
    const auto path = dir / "variants.stl";
    test::writeBytes(path, "  solid  part one  \r\n"
                           "FACET NORMAL 0 0 1\r\n\tOUTER LOOP\r\n"
                           "\t\tVERTEX 0 0 0\r\n\t\tVERTEX 1.0e0 +0 0\r\n\t\tVERTEX 0   1E+0\t0\r\n"
                           "\tENDLOOP\r\nENDFACET\r\n"
                           "endsolid part one\r\n"
                           "solid\n"
                           "facet normal nan nan nan outer loop vertex 0 0 1.0 vertex 2e0 0 1 "
                           "vertex 0 0.3e1 10e-1 endloop endfacet\n"
                           "endsolid");
    std::size_t nonFinite = 99;
    const auto read = readStl(path, &nonFinite);
    REQUIRE(read.ok());
    CHECK(nonFinite == 0); // a NaN facet normal is ignored: normals are recomputed
    CHECK(cornersOf(*read) == std::vector<Corners>{kTriangleA, kTriangleB});
}

TEST_CASE("ASCII STL written on a single line")
{
    const auto dir = test::scratchDir("stl_ascii_one_line");
    const auto path = dir / "one_line.stl";
    test::writeBytes(path, "solid facet normal 0 0 1 outer loop vertex 0 0 0 vertex 1 0 0 vertex 0 1 0 "
                           "endloop endfacet endsolid");
    const auto read = readStl(path);
    REQUIRE(read.ok());
    CHECK(cornersOf(*read) == std::vector<Corners>{kTriangleA});
}

TEST_CASE("NaN and Inf triangles are dropped and counted, binary and ASCII")
{
    const auto dir = test::scratchDir("stl_non_finite");
    const float nan = std::numeric_limits<float>::quiet_NaN();
    const float inf = std::numeric_limits<float>::infinity();
    const Corners withNan{glm::vec3(0, nan, 0), glm::vec3(1, 0, 0), glm::vec3(0, 1, 0)};
    const Corners withInf{glm::vec3(0, 0, 0), glm::vec3(1, 0, 0), glm::vec3(0, 1, -inf)};
    const auto binary = dir / "binary.stl";
    test::writeBytes(binary, test::binaryStlBytes("nan test", 3, {withNan, kTriangleA, withInf}));
    std::size_t nonFinite = 0;
    auto read = readStl(binary, &nonFinite);
    REQUIRE(read.ok());
    CHECK(nonFinite == 2);
    CHECK(cornersOf(*read) == std::vector<Corners>{kTriangleA});

    const auto ascii = dir / "ascii.stl";
    test::writeBytes(
        ascii, "solid s\n"
               "facet normal 0 0 1 outer loop vertex 0 0 0 vertex 1 0 0 vertex 0 1 0 endloop endfacet\n"
               "facet normal 0 0 1 outer loop vertex nan 0 0 vertex 1 0 0 vertex 0 1 0 endloop endfacet\n"
               "facet normal 0 0 1 outer loop vertex 0 0 0 vertex -inf 0 0 vertex 0 1 0 endloop endfacet\n"
               "facet normal 0 0 1 outer loop vertex 0 0 0 vertex 1e999 0 0 vertex 0 1 0 endloop endfacet\n"
               "endsolid s\n");
    read = readStl(ascii, &nonFinite);
    REQUIRE(read.ok());
    CHECK(nonFinite == 3);
    CHECK(cornersOf(*read) == std::vector<Corners>{kTriangleA});
}

TEST_CASE("a large binary STL reads whole, read in blocks or (padded) at once")
{
    // More triangles than one read block, with NaN triangles on both sides of a block edge.
    const auto dir = test::scratchDir("stl_large_binary");
    const TriMesh soup = test::randomSoup(20000);
    std::vector<Corners> triangles = cornersOf(soup);
    const float nan = std::numeric_limits<float>::quiet_NaN();
    triangles[8191][1].z = nan;
    triangles[8192][0].x = nan;
    std::vector<Corners> finite = triangles;
    finite.erase(finite.begin() + 8191, finite.begin() + 8193);
    const std::string bytes = test::binaryStlBytes("large", 20000, triangles);
    for (const std::size_t padding : {0, 3}) {
        const auto path = dir / "large.stl";
        test::writeBytes(path, bytes + std::string(padding, '\0'));
        std::size_t nonFinite = 0;
        const auto read = readStl(path, &nonFinite);
        INFO("padding " << padding);
        REQUIRE(read.ok());
        CHECK(nonFinite == 2);
        CHECK(cornersOf(*read) == finite);
    }
}

TEST_CASE("broken STL files give a message naming the file and the problem")
{
    const auto dir = test::scratchDir("stl_bad_input");
    auto check = [&](const std::string& name, const std::string& bytes, const std::string& problem) {
        const auto path = dir / name;
        test::writeBytes(path, bytes);
        const std::string message = errorOf(readStl(path));
        INFO(message);
        CHECK(message.find("cannot read '" + path.string() + "'") == 0);
        CHECK(message.find(problem) != std::string::npos);
    };
    SUBCASE("missing file")
    {
        const auto path = dir / "missing.stl";
        const std::string message = errorOf(readStl(path));
        CHECK(message == "cannot read '" + path.string() + "': no such file");
    }
    SUBCASE("a folder") { CHECK(errorOf(readStl(dir)).find("is a directory") != std::string::npos); }
    SUBCASE("empty file") { check("empty.stl", "", "the file is empty"); }
    SUBCASE("truncated binary")
    {
        std::vector<Corners> triangles(1200, kTriangleA);
        check("truncated.stl", test::binaryStlBytes("cut short", 5000, triangles) + "partial",
              "file ends after 1200 of 5000 triangles");
    }
    SUBCASE("truncated binary with a 'solid' header")
    {
        check("truncated_solid.stl", test::binaryStlBytes("solid part", 10, {kTriangleA}),
              "file ends after 1 of 10 triangles");
    }
    SUBCASE("shorter than a binary header")
    {
        check("short.stl", "\x01\x02garbage", "too short for a binary STL");
    }
    SUBCASE("text that is not STL")
    {
        check("text.stl", std::string(200, 'x'), "not an STL file: text that does not start with 'solid'");
    }
    SUBCASE("ASCII garbage instead of a number")
    {
        check("garbage_number.stl", "solid s\n facet normal 0 0 1\n  outer loop\n   vertex 1 2 abc\n",
              "line 4: 'abc' is not a number");
    }
    SUBCASE("ASCII garbage instead of a facet")
    {
        check("garbage_facet.stl", "solid s\nhello world\n",
              "line 2: expected 'facet' or 'endsolid', found 'hello'");
    }
    SUBCASE("ASCII facet with a missing vertex")
    {
        check("missing_vertex.stl",
              "solid s\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 "
              "0\nendloop\nendfacet\nendsolid s\n",
              "line 6: expected 'vertex' (a facet has 3 vertices, this one has 2), found 'endloop'");
    }
    SUBCASE("ASCII vertex with two coordinates")
    {
        check("short_vertex.stl", "solid s\nfacet normal 0 0 1\nouter loop\nvertex 0 0\nvertex 1 0 0\n",
              "line 5: 'vertex' is not a number");
    }
    SUBCASE("ASCII file cut inside a facet")
    {
        check("cut_facet.stl", "solid s\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\n",
              "file ends where 'vertex' (a facet has 3 vertices, this one has 1) should follow");
    }
    SUBCASE("ASCII file without endsolid")
    {
        check("no_endsolid.stl",
              "solid s\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 1 "
              "0\nendloop\nendfacet\n",
              "file ends before 'endsolid'");
    }
}

TEST_CASE("a file cut anywhere gives a message naming it, never a crash or a silent part")
{
    const auto dir = test::scratchDir("stl_cut_anywhere");
    // Two triangles reach every state of the ASCII grammar, including a facet after a facet.
    TriMesh pair = test::boxMesh({0.5f, -1.25f, 2.0f}, {3.0f, 4.0f, 5.5f});
    pair.triangles.resize(2);
    const auto whole = dir / "whole.stl";
    for (const StlFormat format : {StlFormat::Binary, StlFormat::Ascii}) {
        REQUIRE(writeStl(whole, pair, format).ok());
        const auto bytes = readWholeFile(whole);
        REQUIRE(bytes.ok());
        // The name after "endsolid" may be cut without loss; nothing before it may.
        const std::size_t complete =
            format == StlFormat::Binary ? bytes->size() : bytes->rfind("endsolid") + 8;
        const auto cut = dir / "cut.stl";
        for (std::size_t length = 0; length < bytes->size(); length += 2) {
            test::writeBytes(cut, std::string_view(*bytes).substr(0, length));
            const auto read = readStl(cut);
            INFO("format " << (format == StlFormat::Binary ? "binary" : "ASCII") << ", cut at " << length);
            if (length < complete) {
                REQUIRE_FALSE(read.ok());
                CHECK(read.error().find("cannot read '" + cut.string() + "': ") == 0);
            } else {
                REQUIRE(read.ok());
                CHECK(cornersOf(*read) == cornersOf(pair));
            }
        }
    }
}
