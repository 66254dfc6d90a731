// loadMesh: reader choice, clean-up with counts, scaling, normals, the
// unit-size warning, and the real skull when the shared data is there.
#include <doctest/doctest.h>

#include <algorithm>
#include <chrono>
#include <limits>

#include "mesh/mesh_io.h"
#include "mesh/mesh_topology.h"
#include "support/stl_bytes.h"
#include "support/test_files.h"
#include "support/test_meshes.h"

using namespace platefit;
using test::Corners;

namespace {

// A box as an STL file has it: every triangle with its own three corners.
std::vector<Corners> boxSoup(glm::vec3 lo, glm::vec3 hi)
{
    const TriMesh box = test::boxMesh(lo, hi);
    std::vector<Corners> soup;
    for (const glm::uvec3& t : box.triangles) {
        soup.push_back({box.positions[t.x], box.positions[t.y], box.positions[t.z]});
    }
    return soup;
}

std::filesystem::path writeSoup(const std::filesystem::path& path, const std::vector<Corners>& soup)
{
    test::writeBytes(path, test::binaryStlBytes("test", static_cast<std::uint32_t>(soup.size()), soup));
    return path;
}

std::string errorOf(const Expected<LoadedMesh>& result)
{
    REQUIRE_FALSE(result.ok());
    return result.error();
}

bool mentions(const std::vector<std::string>& warnings, const std::string& text)
{
    return std::any_of(warnings.begin(), warnings.end(),
                       [&](const std::string& w) { return w.find(text) != std::string::npos; });
}

} // namespace

TEST_CASE("an STL box loads welded, closed, with outward normals and no warning")
{
    const auto dir = test::scratchDir("load_box");
    // The extension is matched without regard to case.
    const auto path = writeSoup(dir / "BOX.STL", boxSoup({0, 0, 0}, {40, 30, 20}));
    const auto loaded = loadMesh(path);
    REQUIRE(loaded.ok());
    const TriMesh& mesh = loaded->mesh;
    CHECK(loaded->report.trianglesRead == 12);
    CHECK(loaded->report.verticesWelded == 36 - 8);
    CHECK(loaded->report.degenerateRemoved == 0);
    CHECK(loaded->report.nonFiniteDropped == 0);
    CHECK(loaded->report.warnings.empty());
    CHECK(mesh.positions.size() == 8);
    const ShellCheck shell = checkShell(mesh);
    CHECK(shell.closedOutward());
    CHECK(shell.volume == doctest::Approx(40.0 * 30.0 * 20.0));
    REQUIRE(mesh.normals.size() == 8);
    const glm::vec3 centre(20, 15, 10);
    for (std::size_t i = 0; i < 8; ++i) {
        CHECK(glm::dot(mesh.normals[i], mesh.positions[i] - centre) > 0.0f);
    }
}

TEST_CASE("degenerate triangles are removed and counted")
{
    const auto dir = test::scratchDir("load_degenerate");
    auto soup = boxSoup({0, 0, 0}, {40, 30, 20});
    soup.push_back({glm::vec3(0, 0, 0), glm::vec3(0, 0, 0), glm::vec3(40, 0, 0)});  // repeated corner
    soup.push_back({glm::vec3(0, 0, 0), glm::vec3(20, 0, 0), glm::vec3(40, 0, 0)}); // collinear
    const auto loaded = loadMesh(writeSoup(dir / "box.stl", soup));
    REQUIRE(loaded.ok());
    CHECK(loaded->report.trianglesRead == 14);
    CHECK(loaded->report.degenerateRemoved == 2);
    CHECK(loaded->mesh.triangles.size() == 12);
    CHECK(loaded->mesh.positions.size() == 8); // (20, 0, 0) was used by a removed triangle only
    CHECK(checkShell(loaded->mesh).closedOutward());
    CHECK(test::normalsNotAreaWeighted(loaded->mesh) == 0); // those of the triangles kept
}

TEST_CASE("the scale option converts units, and a mesh of the wrong size warns")
{
    const auto dir = test::scratchDir("load_scale");
    const auto metres = writeSoup(dir / "metres.stl", boxSoup({0, 0, 0}, {0.04f, 0.03f, 0.02f}));
    const auto unscaled = loadMesh(metres);
    REQUIRE(unscaled.ok());
    REQUIRE(unscaled->report.warnings.size() == 1);
    CHECK(mentions(unscaled->report.warnings, "'" + metres.string() + "'"));
    CHECK(mentions(unscaled->report.warnings, "it may be in m (x1000 to mm)"));
    CHECK_FALSE(mentions(unscaled->report.warnings, "--")); // options are the CLI's to name
    CHECK(unscaled->report.implausibleSize);
    CHECK(unscaled->report.likelyScale == 1000.0f);

    const auto scaled = loadMesh(metres, LoadOptions{1000.0f});
    REQUIRE(scaled.ok());
    CHECK(scaled->report.warnings.empty());
    const Box box = boundingBox(scaled->mesh);
    CHECK(box.max.x == doctest::Approx(40.0f));
    CHECK(box.max.y == doctest::Approx(30.0f));
    CHECK(checkShell(scaled->mesh).volume == doctest::Approx(24000.0).epsilon(1e-4));
    CHECK(test::normalsNotAreaWeighted(scaled->mesh) == 0); // summed before the scaling, the same directions

    const auto microns = loadMesh(writeSoup(dir / "microns.stl", boxSoup({0, 0, 0}, {40000, 30000, 20000})));
    REQUIRE(microns.ok());
    CHECK(mentions(microns->report.warnings, "large for a bone in mm"));
    CHECK(mentions(microns->report.warnings, "it may be in um"));
    CHECK(microns->report.likelyScale == 0.001f);

    CHECK(errorOf(loadMesh(metres, LoadOptions{-2.0f})).find("scale -2 is not a positive number") !=
          std::string::npos);
}

TEST_CASE("NaN triangles are dropped with a warning; an error when nothing is left")
{
    const auto dir = test::scratchDir("load_non_finite");
    const float nan = std::numeric_limits<float>::quiet_NaN();
    const Corners bad{glm::vec3(nan, 0, 0), glm::vec3(1, 0, 0), glm::vec3(0, 1, 0)};
    auto soup = boxSoup({0, 0, 0}, {40, 30, 20});
    soup.push_back(bad);
    const auto loaded = loadMesh(writeSoup(dir / "some_nan.stl", soup));
    REQUIRE(loaded.ok());
    CHECK(loaded->report.trianglesRead == 13);
    CHECK(loaded->report.nonFiniteDropped == 1);
    CHECK(mentions(loaded->report.warnings, "dropped 1 of 13 triangles with NaN or infinite coordinates"));
    CHECK(checkShell(loaded->mesh).closedOutward());

    const auto allBad = writeSoup(dir / "all_nan.stl", {bad, bad});
    const std::string message = errorOf(loadMesh(allBad));
    CHECK(message == "cannot read '" + allBad.string() +
                         "': no usable triangles: all 2 have NaN or infinite coordinates");
}

TEST_CASE("files without usable triangles and unknown file types are errors")
{
    const auto dir = test::scratchDir("load_unusable");
    const auto none = writeSoup(dir / "none.stl", {});
    CHECK(errorOf(loadMesh(none)) == "cannot read '" + none.string() + "': the file holds no triangles");

    const Corners flat{glm::vec3(0, 0, 0), glm::vec3(1, 1, 1), glm::vec3(2, 2, 2)};
    const auto degenerate = writeSoup(dir / "flat.stl", {flat, flat});
    CHECK(errorOf(loadMesh(degenerate)).find("no usable triangles: all 2 are degenerate") !=
          std::string::npos);

    const auto ply = dir / "mesh.ply";
    test::writeBytes(ply, "ply\n");
    CHECK(errorOf(loadMesh(ply)) ==
          "cannot read '" + ply.string() + "': unknown file type '.ply' (expected .stl or .obj)");
    const auto missing = dir / "missing.stl";
    CHECK(errorOf(loadMesh(missing)) == "cannot read '" + missing.string() + "': no such file");
}

TEST_CASE("the shared skull loads welded, closed and of plausible size")
{
    const auto path = test::sharedDataDir() / "skull_yahoo.stl";
    if (!std::filesystem::exists(path)) {
        MESSAGE("skipped: " << path.string() << " is absent");
        return;
    }
    // Timing is reported, not asserted: the fastest of three loads, the first one cold.
    double fastestMs = 1e30;
    auto loaded = loadMesh(path);
    for (int run = 0; run < 3; ++run) {
        const auto start = std::chrono::steady_clock::now();
        loaded = loadMesh(path);
        const std::chrono::duration<double, std::milli> took = std::chrono::steady_clock::now() - start;
        fastestMs = std::min(fastestMs, took.count());
    }
    MESSAGE("loadMesh(skull_yahoo.stl), read + clean + weld + normals: " << fastestMs << " ms");
    REQUIRE(loaded.ok());
    const TriMesh& mesh = loaded->mesh;
    CHECK(loaded->report.trianglesRead == 100002);
    CHECK(loaded->report.nonFiniteDropped == 0);
    CHECK(loaded->report.warnings.empty());
    CHECK(mesh.triangles.size() + loaded->report.degenerateRemoved == 100002);
    const ShellCheck shell = checkShell(mesh);
    CHECK(shell.closedOutward());
    CHECK(shell.components == 1);
    // A closed triangle mesh has 3F = 2E, and welding leaves V = E - F + chi vertices.
    CHECK(2 * shell.edges == 3 * mesh.triangles.size());
    CHECK(mesh.positions.size() == shell.edges - mesh.triangles.size() + shell.eulerCharacteristic);
    CHECK(test::normalsNotAreaWeighted(mesh) == 0);
    const glm::vec3 size = boundingBox(mesh).size();
    CHECK(size.x == doctest::Approx(135.0).epsilon(0.01));
    CHECK(size.y == doctest::Approx(188.0).epsilon(0.01));
    CHECK(size.z == doctest::Approx(216.0).epsilon(0.01));
}
