// The Move fragments tool driven without a window: a click on the displaced
// blob selects the fragment under it, a drag moves it on the view plane (its
// centre follows the mouse), a drag along a ring turns it about its centre,
// each drag one undo step that gives back the plan exactly.
#include <doctest/doctest.h>

#include <cmath>
#include <optional>

#include <glm/gtc/quaternion.hpp>

#include "app/window/detail/fragment_tool.h"
#include "app_fixtures.h"
#include "core/stopwatch.h"
#include "mesh/mesh_io.h"
#include "support/fragment_shapes.h"
#include "support/test_files.h"

namespace platefit {

namespace {

// The area-weighted centre of the triangles' surface, worked out here.
glm::dvec3 centreOf(const TriMesh& mesh, const std::vector<std::uint32_t>& triangles)
{
    glm::dvec3 sum(0.0);
    double area = 0.0;
    for (const std::uint32_t t : triangles) {
        const glm::dvec3 a(mesh.positions[mesh.triangles[t].x]);
        const glm::dvec3 b(mesh.positions[mesh.triangles[t].y]);
        const glm::dvec3 c(mesh.positions[mesh.triangles[t].z]);
        const double w = 0.5 * glm::length(glm::cross(b - a, c - a));
        sum += w * (a + b + c) / 3.0;
        area += w;
    }
    return sum / area;
}

// The viewer's bench on the displaced blob, the camera 250 mm out from the cut
// piece's site along the line from the blob's centre through it, z up.
struct BlobBench {
    std::filesystem::path folder = test::scratchDir("fragment_tool");
    test::DisplacedBlob blob = test::displacedBlob();
    Workbench bench{test::builtinCatalog()};
    FragmentTool tool{bench};

    BlobBench()
    {
        const auto path = folder / "blob.stl";
        REQUIRE(writeStl(path, blob.displaced));
        REQUIRE(bench.state.openBone(path));
        REQUIRE(bench.state.fragments().size() == 2);
        REQUIRE(bench.state.fragments()[1].triangles == blob.piece); // the cut piece is fragment 2
        bench.view.layout({1100, 800}, {1100, 800});
        Camera& camera = bench.view.camera();
        camera.frame(boundingBox(blob.displaced), bench.view.aspect()); // the clip planes about the blob
        const glm::vec3 outward = glm::normalize(blob.site - test::blobPlacement().apply(glm::vec3(0.0f)));
        camera.setOrientation(glm::quatLookAt(-outward, glm::vec3(0, 0, 1)));
        camera.setPivot(blob.site);
        camera.setDistance(250.0f);
        tool.setOn(true);
    }

    glm::vec2 pixelOf(const glm::dvec3& p) const
    {
        return glm::vec2(bench.view.camera().project(glm::vec3(p), bench.view.size()));
    }
    glm::dvec3 pieceCentre() const { return centreOf(bench.state.bone().mesh(), blob.piece); }
};

} // namespace

TEST_CASE("a click with Move on the bone selects the fragment under it by its number")
{
    BlobBench b;
    const Camera& camera = b.bench.view.camera();
    CHECK_FALSE(b.tool.selected());
    // The cut piece faces the eye: the middle of its surface is under its centre's pixel.
    REQUIRE(b.tool.pressAt(b.pixelOf(b.pieceCentre())));
    b.tool.release();
    REQUIRE(b.tool.selected());
    CHECK(*b.tool.selected() + 1 == 2);
    // 30 mm beside the piece (its cut is 16 mm about the site), across the line of sight: the blob's body.
    const glm::vec3 across = glm::normalize(glm::cross(camera.forward(), glm::vec3(0, 0, 1)));
    REQUIRE(b.tool.pressAt(b.pixelOf(glm::dvec3(b.blob.site + 30.0f * across))));
    b.tool.release();
    REQUIRE(b.tool.selected());
    CHECK(*b.tool.selected() + 1 == 1);
    // Off the bone the press is not the tool's (the view turns), and the selection stays.
    CHECK_FALSE(b.tool.pressAt({2.0f, 2.0f}));
    CHECK(*b.tool.selected() + 1 == 1);
    // Clicks move nothing, so they leave no undo step.
    CHECK(b.bench.history.undoSteps() == 0);
    // Off, the tool takes no click.
    b.tool.setOn(false);
    CHECK_FALSE(b.tool.pressAt(b.pixelOf(b.pieceCentre())));
}

TEST_CASE("a drag moves the fragment on the view plane with the mouse, one undo step")
{
    BlobBench b;
    const Camera& camera = b.bench.view.camera();
    const std::string before = test::planText(b.bench.state, b.folder / "before.json");
    const glm::dvec3 start = b.pieceCentre();
    const glm::vec2 from = b.pixelOf(start);
    const glm::vec2 offset{60.0f, -35.0f};
    REQUIRE(b.tool.pressAt(from));
    for (int step = 1; step <= 4; ++step) {
        CHECK(b.tool.dragTo(from + offset * (float(step) / 4.0f)));
    }
    CHECK_FALSE(b.tool.dragTo(from + offset)); // the mouse has not moved: nothing to do
    b.tool.release();

    const glm::dvec3 end = b.pieceCentre();
    // On the plane facing the eye, and under the mouse: the centre's pixel moved by the offset.
    CHECK(std::abs(glm::dot(end - start, glm::dvec3(camera.forward()))) < 1e-3);
    const glm::vec2 moved = b.pixelOf(end) - from;
    CHECK(moved.x == doctest::Approx(offset.x).epsilon(0.002));
    CHECK(moved.y == doctest::Approx(offset.y).epsilon(0.002));
    CHECK(glm::length(end - start) > 5.0);
    // Only fragment 2 moved.
    REQUIRE(b.bench.state.fragmentPoses().size() == 1);
    CHECK(b.bench.state.fragmentPoses()[0].number == 2);
    CHECK(test::rmsFromHome(b.blob.displaced, b.bench.state.bone().mesh(),
                            b.bench.state.fragments()[0].triangles) == 0.0);

    CHECK(b.bench.history.undoSteps() == 1);
    const std::string after = test::planText(b.bench.state, b.folder / "after.json");
    CHECK(after != before);
    REQUIRE(b.bench.history.undo(b.bench.state));
    CHECK(test::planText(b.bench.state, b.folder / "undone.json") == before);
    REQUIRE(b.bench.history.redo(b.bench.state));
    CHECK(test::planText(b.bench.state, b.folder / "redone.json") == after);
}

TEST_CASE("a drag along a ring turns the fragment about that axis through its centre")
{
    BlobBench b;
    REQUIRE(b.tool.pressAt(b.pixelOf(b.pieceCentre()))); // selects fragment 2
    b.tool.release();
    const std::vector<HandleRing> rings = b.tool.rings();
    REQUIRE(rings.size() == 3);
    const HandleRing& ring = rings[0];
    // The ring about x, nearly face-on from the eye out along the site's side.
    REQUIRE(glm::all(glm::equal(ring.axis, glm::vec3(1, 0, 0))));
    CHECK(glm::length(glm::dvec3(ring.centre) - b.pieceCentre()) < 1e-3);
    const TriMesh before = b.bench.state.bone().mesh();
    // Two points of the ring 30 degrees apart, counter-clockwise about +x (from +y toward +z).
    const auto onRing = [&](double degrees) {
        const double a = glm::radians(degrees);
        return glm::dvec3(ring.centre) + double(ring.radius) * glm::dvec3(0.0, std::cos(a), std::sin(a));
    };
    REQUIRE(b.tool.pressAt(b.pixelOf(onRing(35.0))));
    CHECK(b.tool.hoveredRing() == 0);
    CHECK(b.tool.dragTo(b.pixelOf(onRing(50.0))));
    CHECK(b.tool.dragTo(b.pixelOf(onRing(65.0))));
    b.tool.release();
    CHECK(b.bench.history.undoSteps() == 1);

    // +30 degrees about +x: +y turns toward +z (columns: the images of x, y, z).
    const double c = std::cos(glm::radians(30.0)), s = std::sin(glm::radians(30.0));
    RigidMotion expected;
    expected.rotation = glm::dmat3(1.0, 0.0, 0.0, 0.0, c, s, 0.0, -s, c);
    expected.translation = glm::dvec3(ring.centre) - expected.rotation * glm::dvec3(ring.centre);
    // The piece now is where that turn puts it as it was: run the turn back on it.
    CHECK(test::rmsFromHome(before, b.bench.state.bone().mesh(), b.blob.piece, inverse(expected)) < 0.01);
    CHECK(glm::length(b.pieceCentre() - glm::dvec3(ring.centre)) < 1e-3);
}

TEST_CASE("Esc leaves Move fragments, and a bone in one piece has no fragments to move")
{
    BlobBench b;
    CHECK(b.tool.on());
    CHECK(b.tool.leave());
    CHECK_FALSE(b.tool.on());
    CHECK_FALSE(b.tool.leave());
    CHECK(b.tool.rings().empty());

    Workbench single(test::builtinCatalog());
    REQUIRE(single.state.openBone(test::writePlane(b.folder)));
    FragmentTool tool(single);
    tool.setOn(true);
    CHECK_FALSE(tool.available());
    CHECK_FALSE(tool.on());
    tool.select(0);
    CHECK_FALSE(tool.selected());
}

TEST_CASE("on the skull, a piece of the zygoma dragged follows the mouse (each step timed)")
{
    const std::optional<test::CheekCut> skull = test::skullCheekCut();
    if (!skull) {
        MESSAGE("skipped: skull_yahoo.stl is absent");
        return;
    }
    const auto cutPath = test::scratchDir("fragment_tool_skull") / "skull_cut.stl";
    REQUIRE(writeStl(cutPath, skull->cut));

    Workbench bench(test::builtinCatalog());
    REQUIRE(bench.state.openBone(cutPath));
    REQUIRE(bench.state.fragments().size() >= 2);
    bench.view.layout({1100, 800}, {1100, 800});
    Camera& camera = bench.view.camera();
    camera.frame(boundingBox(bench.state.bone().mesh()), bench.view.aspect());
    camera.setOrientation(glm::quatLookAt(-skull->eyeward, glm::vec3(0, 0, 1)));
    camera.setPivot(skull->cheek);
    camera.setDistance(300.0f);
    FragmentTool tool(bench);
    tool.setOn(true);
    const auto pixelOf = [&](const glm::dvec3& p) {
        return glm::vec2(camera.project(glm::vec3(p), bench.view.size()));
    };
    const glm::vec2 from = pixelOf(glm::dvec3(skull->cheek));
    REQUIRE(tool.pressAt(from));
    REQUIRE(tool.selected());
    REQUIRE(*tool.selected() > 0); // not the skull's body
    const std::vector<std::uint32_t> piece = bench.state.fragments()[*tool.selected()].triangles;
    const glm::dvec3 start = centreOf(bench.state.bone().mesh(), piece);
    const glm::vec2 offset{30.0f, 20.0f};
    constexpr int steps = 5;
    Stopwatch clock;
    for (int step = 1; step <= steps; ++step) {
        CHECK(tool.dragTo(from + offset * (float(step) / float(steps))));
    }
    const double perStep = clock.elapsedMs() / steps;
    tool.release();
    // The point grabbed, on the plane through the centre facing the eye, follows the mouse: so does the
    // centre.
    const glm::vec2 moved = pixelOf(centreOf(bench.state.bone().mesh(), piece)) - pixelOf(start);
    CHECK(glm::length(moved - offset) < 0.1f);
    CHECK(bench.history.undoSteps() == 1);
    MESSAGE("skull of " << bench.state.bone().mesh().triangles.size() << " triangles, zygoma piece of "
                        << piece.size() << ": " << perStep << " ms a drag step (moveFragment)");
}

} // namespace platefit
