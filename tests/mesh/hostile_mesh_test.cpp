// Hostile mesh files (issue 11, defects 4, 5, 9): FIFOs and devices are
// refused without blocking, files past the size limit are refused unread, a
// sparse binary STL is judged by its header, and OBJ faces of more than 255
// corners are read whole.
#include <doctest/doctest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include <sys/stat.h>
#include <unistd.h>

#include "core/file_io.h"
#include "core/limits.h"
#include "mesh/mesh_io.h"
#include "support/test_files.h"

using namespace platefit;

namespace {

bool has(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

// A regular n-gon of radius 10 in z = 0 (counter-clockwise), then one triangle
// after it, so that a face read short would shift the triangle's corners.
std::string polygonObj(int n)
{
    std::string text;
    for (int i = 0; i < n; ++i) {
        const double a = 2.0 * M_PI * i / n;
        text += "v " + std::to_string(10.0 * std::cos(a)) + " " + std::to_string(10.0 * std::sin(a)) + " 0\n";
    }
    text += "v 0 0 5\nv 1 0 5\nv 0 1 5\nf";
    for (int i = 1; i <= n; ++i) {
        text += " " + std::to_string(i);
    }
    text += "\nf " + std::to_string(n + 1) + " " + std::to_string(n + 2) + " " + std::to_string(n + 3) + "\n";
    return text;
}

double area(const TriMesh& mesh, std::size_t t) { return 0.5 * glm::length(triangleAreaNormal(mesh, t)); }

} // namespace

TEST_CASE("defect 9: OBJ faces of 256 and 300 corners are read whole, and the faces after them stay in place")
{
    for (const int n : {255, 256, 300, 1000}) {
        INFO(n);
        const auto read = parseObj(polygonObj(n), "cannot read 'x.obj': ");
        REQUIRE(read.ok());
        const TriMesh& mesh = read->mesh;
        REQUIRE(mesh.triangles.size() == std::size_t(n - 2) + 1);
        double polygonArea = 0.0;
        for (std::size_t t = 0; t + 1 < mesh.triangles.size(); ++t) {
            polygonArea += area(mesh, t);
            CHECK(triangleAreaNormal(mesh, t).z > 0.0f); // the winding is kept
        }
        // A regular n-gon of radius r has area n r^2 sin(2 pi / n) / 2.
        CHECK(polygonArea == doctest::Approx(0.5 * n * 100.0 * std::sin(2.0 * M_PI / n)).epsilon(1e-4));
        const glm::uvec3 last = mesh.triangles.back();
        CHECK(last == glm::uvec3(std::uint32_t(n), std::uint32_t(n + 1), std::uint32_t(n + 2)));
    }
}

TEST_CASE("an OBJ face past the corner limit is refused with its line; a hostile concave face ends quickly")
{
    std::string face = "v 0 0 0\nv 1 0 0\nv 0 1 0\n# a comment line\nf";
    for (std::size_t i = 0; i < limits::kMaxFaceVertices + 1; ++i) {
        face += " " + std::to_string(1 + i % 3);
    }
    const auto refused = parseObj(face + "\n", "cannot read 'x.obj': ");
    REQUIRE_FALSE(refused.ok());
    CHECK(has(refused.error(), "line 5: a face of 65537 corners"));
    // A comb (a concave outline whose ears are all near its end) of 20 000
    // corners: ear clipping's worst case, bounded by its work budget.
    std::string comb;
    const int teeth = 5000;
    for (int i = 0; i < teeth; ++i) {
        comb += "v " + std::to_string(2 * i) + " 0 0\nv " + std::to_string(2 * i + 1) + " 0 0\n";
    }
    for (int i = teeth - 1; i >= 0; --i) {
        comb += "v " + std::to_string(2 * i + 1) + " 10 0\nv " + std::to_string(2 * i) + " 1 0\n";
    }
    comb += "f";
    for (int i = 1; i <= 4 * teeth; ++i) {
        comb += " " + std::to_string(i);
    }
    const auto read = parseObj(comb + "\n", "cannot read 'comb.obj': ");
    REQUIRE(read.ok());
    CHECK(read->mesh.triangles.size() == std::size_t(4 * teeth - 2));
}

TEST_CASE("defect 4: a FIFO as a mesh is refused at once, never opened for a blocking read")
{
    const auto folder = test::scratchDir("hostile_fifo");
    const auto fifo = folder / "bone.stl";
    REQUIRE(::mkfifo(fifo.c_str(), 0600) == 0);
    const auto stl = loadMesh(fifo);
    REQUIRE_FALSE(stl.ok());
    CHECK(has(stl.error(), "cannot read '" + fifo.string() + "': it is a FIFO"));
    const auto obj = folder / "bone.obj";
    REQUIRE(::mkfifo(obj.c_str(), 0600) == 0);
    const auto read = loadMesh(obj);
    REQUIRE_FALSE(read.ok());
    CHECK(has(read.error(), "it is a FIFO"));
}

TEST_CASE("defect 5: /dev/zero and files past the size limit are refused unread")
{
    const auto zero = readStl("/dev/zero");
    REQUIRE_FALSE(zero.ok());
    CHECK(has(zero.error(), "it is a device"));
    CHECK_FALSE(readWholeFile("/dev/zero").ok());
    // Sparse files: no disk space, any size.
    const auto folder = test::scratchDir("hostile_size");
    const auto big = folder / "big.stl";
    std::ofstream(big).close();
    std::filesystem::resize_file(big, limits::kMaxFileBytes + 1);
    const auto tooLarge = readStl(big);
    REQUIRE_FALSE(tooLarge.ok());
    CHECK(has(tooLarge.error(), "the file has 4294967297 bytes, more than the 4294967296 platefit reads"));
    const auto text = readWholeFile(big);
    REQUIRE_FALSE(text.ok());
    CHECK(has(text.error(), "more than the"));
    // 2 GB whose header says 0 triangles: the rest is padding, judged without reading it.
    const auto sparse = folder / "sparse.stl";
    std::ofstream(sparse).close();
    std::filesystem::resize_file(sparse, std::uintmax_t{2} << 30);
    const auto empty = loadMesh(sparse);
    REQUIRE_FALSE(empty.ok());
    CHECK(has(empty.error(), "the file holds no triangles"));
}

TEST_CASE("a binary STL that claims 2^32 - 1 triangles and holds one is refused by its size")
{
    const auto path = test::scratchDir("hostile_count") / "claim.stl";
    std::string bytes(84 + 50, '\1');
    bytes[80] = bytes[81] = bytes[82] = bytes[83] = '\xff';
    test::writeBytes(path, bytes);
    const auto read = readStl(path);
    REQUIRE_FALSE(read.ok());
    CHECK(has(read.error(), "file ends after 1 of 4294967295 triangles"));
}
