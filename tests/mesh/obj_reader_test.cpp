// OBJ reading: polygons (convex and concave) triangulated with their winding
// kept, relative indices, and out-of-range indices reported, never followed.
#include <doctest/doctest.h>

#include "mesh/mesh_io.h"
#include "mesh/mesh_topology.h"
#include "support/test_files.h"

using namespace platefit;

namespace {

std::filesystem::path writeObj(const std::string& dirName, const std::string& text)
{
    const auto path = test::scratchDir(dirName) / "mesh.obj";
    test::writeBytes(path, text);
    return path;
}

double totalArea(const TriMesh& mesh)
{
    double area = 0.0;
    for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
        area += 0.5 * glm::length(triangleAreaNormal(mesh, t));
    }
    return area;
}

// A 20 x 30 x 40 box whose faces are quads, counter-clockwise from outside.
const char* kQuadBox = "# box\n"
                       "v 0 0 0\nv 20 0 0\nv 0 30 0\nv 20 30 0\n"
                       "v 0 0 40\nv 20 0 40\nv 0 30 40\nv 20 30 40\n"
                       "g box\n"
                       "f 1 3 4 2\nf 5 6 8 7\nf 1 2 6 5\nf 3 7 8 4\nf 1 5 7 3\nf 2 4 8 6\n";

} // namespace

TEST_CASE("an OBJ box of quads loads as a closed outward shell")
{
    const auto loaded = loadMesh(writeObj("obj_quad_box", kQuadBox));
    REQUIRE(loaded.ok());
    CHECK(loaded->report.trianglesRead == 12);
    CHECK(loaded->report.warnings.empty());
    CHECK(loaded->mesh.positions.size() == 8);
    const ShellCheck shell = checkShell(loaded->mesh);
    CHECK(shell.closedOutward());
    CHECK(shell.volume == doctest::Approx(20.0 * 30.0 * 40.0));
}

TEST_CASE("a concave polygon is split inside its outline, keeping its winding")
{
    // An L: a 3 x 3 square with the 2 x 2 upper right corner cut away (area 5),
    // starting at (3, 0), which does not see every corner (a fan from it fails),
    // written in its plane z = 1 and with slash-separated texture/normal indices.
    const auto path = writeObj("obj_concave", "v 0 0 1\nv 3 0 1\nv 3 1 1\nv 1 1 1\nv 1 3 1\nv 0 3 1\n"
                                              "vt 0 0\nvn 0 0 1\n"
                                              "f 2/1/1 3/1/1 4/1/1 5/1/1 6/1/1 1/1/1\n");
    const auto read = readObj(path);
    REQUIRE(read.ok());
    REQUIRE(read->triangles.size() == 4);
    CHECK(totalArea(*read) == doctest::Approx(5.0));
    for (std::size_t t = 0; t < read->triangles.size(); ++t) {
        const glm::vec3 n = triangleAreaNormal(*read, t);
        CHECK(n.z > 0.0f);
        // No triangle may cover the cut-away corner, whose centre is (2, 2).
        const glm::uvec3 tri = read->triangles[t];
        const glm::vec3 centroid =
            (read->positions[tri.x] + read->positions[tri.y] + read->positions[tri.z]) / 3.0f;
        CHECK_FALSE((centroid.x > 1.0f && centroid.y > 1.0f));
    }
}

TEST_CASE("relative (negative) indices and several objects")
{
    const auto path =
        writeObj("obj_relative", "o first\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf -3 -2 -1\n"
                                 "o second\nv 0 0 1\nv 2 0 1\nv 2 2 1\nv 0 2 1\nf -4 -3 -2 -1\n");
    const auto read = readObj(path);
    REQUIRE(read.ok());
    CHECK(read->triangles.size() == 3);
    CHECK(totalArea(*read) == doctest::Approx(0.5 + 4.0));
}

TEST_CASE("bad OBJ files give a message naming the file and the problem")
{
    auto errorFor = [](const std::string& dirName, const std::string& text) {
        const auto path = writeObj(dirName, text);
        const auto read = loadMesh(path);
        REQUIRE_FALSE(read.ok());
        INFO(read.error());
        CHECK(read.error().find("cannot read '" + path.string() + "': ") == 0);
        return read.error();
    };
    CHECK(errorFor("obj_bad_triangle", "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nf 1 2 3\nf 1 2 9\n")
              .find("face 2 refers to vertex 9, but the file has only 4 vertices") != std::string::npos);
    CHECK(errorFor("obj_bad_quad", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3 7\n")
              .find("face 1 refers to vertex 7, but the file has only 3 vertices") != std::string::npos);
    CHECK(errorFor("obj_bad_polygon", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3 1000000 5 6\n")
              .find("refers to vertex 1000000") != std::string::npos);
    CHECK(errorFor("obj_bad_relative", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf -1 -2 -5\n")
              .find("relative vertex index that points before the first vertex") != std::string::npos);
    CHECK(errorFor("obj_zero_index", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 0 1 2\n").find("zero") !=
          std::string::npos);
    CHECK(errorFor("obj_no_faces", "v 0 0 0\nv 1 0 0\n").find("the file holds no triangles") !=
          std::string::npos);
    CHECK(errorFor("obj_empty", "").find("the file is empty") != std::string::npos);
}
