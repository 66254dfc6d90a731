// The viewer's interactive input under a virtual display, driven by real X
// events (xdotool): Alt+click on a box's front face places the plate there, two
// wheel notches turn it by two wheel steps, Ctrl+K keeps it, Ctrl+S saves the
// plan and Ctrl+E exports the plates; dragging a baseline marker with Alt held
// bends the baseline through the point it was dropped on, and a shaped plate's
// arm end the arm toward it; a new value typed
// into the Bone threshold slider of a plan on a CT volume moves its plate onto
// the new surface; another volume opened from the panel is cancelled with Esc
// (the plan stays) and opened with Enter; the file browser opens a folder as a
// DICOM series; closing the window with an unsaved plate asks first. Skips when
// xdotool or Xvfb is missing.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <limits>
#include <string>

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

#include "mesh/mesh_io.h"
#include "mesh/mesh_topology.h"
#include "planning/bone/bone.h"
#include "planning/bone/surface.h"
#include "planning/catalog/catalog.h"
#include "planning/pipeline/plate_pipeline.h"
#include "planning/plan/plan.h"
#include "render/camera.h"
#include "support/synthetic_surfaces.h"
#include "support/synthetic_volumes.h"
#include "support/test_files.h"
#include "viewer_drive.h"

namespace platefit {
namespace {

using test::canDriveX;
using test::CoronalBox;
using test::degreesBetween;
using test::drive;
using test::quoted;
using test::wheelStepDegrees;
constexpr int width = test::driveWidth;
constexpr int height = test::driveHeight;

// A ball of bone in a 48^3 volume of 1 mm voxels: the value is radius - the
// distance from ballCentre, so the surface at threshold t has radius radius - t.
const glm::vec3 ballCentre(24.0f);

Volume ballVolume(float radius)
{
    return test::sampleVolume({48, 48, 48}, glm::vec3(1.0f), glm::vec3(0.0f), glm::mat3(1.0f),
                              test::ballField(ballCentre, radius));
}

// The plate of the ball plans: kept, on top of the radius-18 ball at threshold 0.
PlannedPlate topPlate()
{
    PlannedPlate top;
    top.id = "M-4138";
    top.centre = ballCentre + glm::vec3(0.0f, 0.0f, 18.0f);
    top.direction = {1.0f, 0.0f, 0.0f};
    top.kept = true;
    return top;
}

// folder/plan.json: the radius-18 ball written to volume, at threshold 0, with topPlate().
std::filesystem::path saveBallPlan(const std::filesystem::path& volume)
{
    test::writeFloatInr(volume, ballVolume(18.0f));
    Plan plan;
    plan.meshPath = volume;
    plan.meshIso = 0.0f;
    plan.plates = {topPlate()};
    std::filesystem::path path = volume.parent_path() / "plan.json";
    REQUIRE(savePlan(plan, path).ok());
    return path;
}

} // namespace

TEST_CASE("Alt+click, wheel, Keep, Ctrl+S and Ctrl+E under real X events")
{
    if (!canDriveX()) {
        return;
    }
    auto folder = test::scratchDir("viewer_input");
    const CoronalBox box(folder);
    const std::filesystem::path& bone = box.file;
    const glm::vec3 target{8.0f, -20.0f, 6.0f}; // on the front face
    const glm::ivec2 click = box.pixel(target);
    const int x = click.x, y = click.y;
    INFO("clicking window pixel " << x << ", " << y);

    std::filesystem::path plan = folder / "box_plan.json"; // the viewer's default paths
    std::filesystem::path exported = folder / "box_plates.stl";
    REQUIRE(drive("drive_viewer.sh", quoted(bone) + " " + std::to_string(width) + "x" +
                                         std::to_string(height) + " " + std::to_string(x) + " " +
                                         std::to_string(y) + " " + quoted(plan) + " " + quoted(exported) +
                                         " " + quoted(folder)) == 0);

    // After the click: the current plate's centre is the clicked surface point.
    auto placed = loadPlan(folder / "placed.json");
    REQUIRE(placed.ok());
    REQUIRE(placed->plates.size() == 1);
    CHECK_FALSE(placed->plates[0].kept);
    CHECK(glm::distance(placed->plates[0].centre, target) < 1.0f);

    // At the end: the same plate, kept, turned by two wheel steps about the face normal.
    auto saved = loadPlan(plan);
    REQUIRE(saved.ok());
    REQUIRE(saved->plates.size() == 1); // the new current plate has no centre yet
    const PlannedPlate& kept = saved->plates[0];
    CHECK(kept.kept);
    CHECK(glm::distance(kept.centre, placed->plates[0].centre) < 1e-3f);
    CHECK(std::abs(degreesBetween(kept.direction, placed->plates[0].direction) - 2.0f * wheelStepDegrees) <
          0.2f);
    CHECK(std::abs(glm::dot(kept.direction, glm::vec3(0.0f, 1.0f, 0.0f))) < 1e-3f); // still in the face

    // The quick export: one closed, outward shell lying on the face around the click.
    auto plates = loadMesh(exported);
    REQUIRE(plates.ok());
    ShellCheck shell = checkShell(plates->mesh);
    CHECK(shell.closedOutward());
    CHECK(shell.components == 1);
    for (const glm::vec3& p : plates->mesh.positions) {
        REQUIRE(glm::distance(p, target) < 20.0f); // M-4138 is 23 mm long
        REQUIRE(p.y < -20.0f + 0.1f);              // on the face, not through it
    }
}

TEST_CASE("a baseline marker dragged with Alt held bends the baseline through where it is dropped")
{
    if (!canDriveX()) {
        return;
    }
    auto folder = test::scratchDir("viewer_marker_drag");
    const CoronalBox box(folder);
    const std::filesystem::path& bone = box.file;

    // The plate is placed at the middle of the front face (y = -20); at angle 0
    // its baseline runs along normalize(N x Z) = -x.
    const glm::vec3 centre{0.0f, -20.0f, 0.0f};
    const glm::vec3 along{-1.0f, 0.0f, 0.0f};
    auto pixel = [&](glm::vec3 p) { return box.pixel(p); };
    // The viewer shows every stride-th sample (1 mm apart) so that markers stay
    // 12 pixels apart; take the shown marker nearest 10 mm from the centre.
    float pixelsPerMm = glm::length(glm::vec2(pixel(centre + 10.0f * along) - pixel(centre))) / 10.0f;
    int stride = static_cast<int>(std::ceil(12.0f / pixelsPerMm));
    float s = static_cast<float>(
        stride * std::max(1, static_cast<int>(std::lround(10.0f / static_cast<float>(stride)))));
    const glm::vec3 from = centre + s * along;
    const glm::vec3 to = from + glm::vec3(0.0f, 0.0f, 4.0f); // 4 mm up the face: an in-plane bend
    glm::ivec2 fromPixel = pixel(from), toPixel = pixel(to);
    INFO("dragging the marker at s = " << s << " mm from pixel " << fromPixel.x << ", " << fromPixel.y
                                       << " to " << toPixel.x << ", " << toPixel.y);

    std::filesystem::path plan = folder / "box_plan.json"; // the viewer's default path
    REQUIRE(drive("drive_marker_drag.sh", quoted(bone) + " 0,-20,0 " + std::to_string(width) + "x" +
                                              std::to_string(height) + " " + std::to_string(fromPixel.x) +
                                              " " + std::to_string(fromPixel.y) + " " +
                                              std::to_string(toPixel.x) + " " + std::to_string(toPixel.y) +
                                              " " + quoted(plan) + " " + quoted(folder)) == 0);

    auto saved = loadPlan(plan);
    REQUIRE(saved.ok());
    REQUIRE(saved->plates.size() == 1);
    const PlannedPlate& dragged = saved->plates[0];
    CHECK_FALSE(dragged.kept);
    CHECK(glm::distance(dragged.direction, along) < 1e-3f);
    REQUIRE(dragged.markers.size() == 1);
    const EditedMarker& marker = dragged.markers[0];
    CHECK(marker.s == doctest::Approx(s).epsilon(0.02));
    CHECK(std::abs(marker.position.y - (-20.0f)) < 0.01f); // slid over the face, not off it
    CHECK(glm::distance(marker.position, to) < 0.6f);      // where it was dropped (pixels are ~0.15 mm)

    // The baseline of the saved plan passes through the dropped marker.
    auto surface = Surface::build(std::make_shared<const TriMesh>(box.mesh));
    REQUIRE(surface.ok());
    auto catalog = Catalog::builtin();
    REQUIRE(catalog.ok());
    PlateGeometry geometry = computePlate(**surface, *catalog, dragged, false);
    REQUIRE(geometry.problem.empty());
    float nearest = std::numeric_limits<float>::infinity();
    for (const BaselineSample& sample : geometry.baseline.samples) {
        nearest = std::min(nearest, glm::distance(sample.p, marker.position));
    }
    CHECK(nearest < 0.05f);
}

TEST_CASE("a shaped plate's arm end dragged with Alt held is saved as its arm marker and bends that arm")
{
    if (!canDriveX()) {
        return;
    }
    auto folder = test::scratchDir("viewer_arm_marker_drag");
    const CoronalBox box(folder);
    auto surface = Surface::build(std::make_shared<const TriMesh>(box.mesh));
    REQUIRE(surface.ok());
    auto catalog = Catalog::builtin();
    REQUIRE(catalog.ok());
    // Y5 at the middle of the front face, as the viewer places it from the command line.
    PlannedPlate planned{"Y5", {0.0f, -20.0f, 0.0f}, directionFromAngle({0.0f, -1.0f, 0.0f}, 0.0f),
                         {},   BaselineMethod::Walk, 1.0f,
                         false};
    const PlateGeometry straight = computePlate(**surface, *catalog, planned, true);
    REQUIRE(straight.implant);
    // Hole 4's ring turned 8 degrees about the junction (hole 3), on the face.
    const glm::vec3 junction = straight.implant->rings[2].centre, end = straight.implant->rings[3].centre;
    const glm::vec3 to =
        junction + glm::angleAxis(glm::radians(8.0f), glm::vec3(0.0f, -1.0f, 0.0f)) * (end - junction);
    const glm::ivec2 fromPixel = box.pixel(end), toPixel = box.pixel(to);
    INFO("dragging hole 4 from pixel " << fromPixel.x << ", " << fromPixel.y << " to " << toPixel.x << ", "
                                       << toPixel.y);
    std::filesystem::path plan = folder / "box_plan.json";
    REQUIRE(drive("drive_marker_drag.sh", quoted(box.file) + " 0,-20,0 " + std::to_string(width) + "x" +
                                              std::to_string(height) + " " + std::to_string(fromPixel.x) +
                                              " " + std::to_string(fromPixel.y) + " " +
                                              std::to_string(toPixel.x) + " " + std::to_string(toPixel.y) +
                                              " " + quoted(plan) + " " + quoted(folder) + " Y5") == 0);

    auto saved = loadPlan(plan);
    REQUIRE(saved.ok());
    REQUIRE(saved->plates.size() == 1);
    const PlannedPlate& dragged = saved->plates[0];
    CHECK(glm::distance(dragged.centre, planned.centre) < 0.01f); // dragged, not placed again
    CHECK(dragged.markers.empty());
    REQUIRE(dragged.armMarkers.size() == 1);
    CHECK(dragged.armMarkers[0].hole == 3);
    CHECK(std::abs(dragged.armMarkers[0].position.y - (-20.0f)) < 0.01f); // slid over the face
    CHECK(glm::distance(dragged.armMarkers[0].position, to) < 0.6f);      // pixels are ~0.15 mm
    // The saved plan bends that arm toward the marker.
    const PlateGeometry bent = computePlate(**surface, *catalog, dragged, true);
    REQUIRE(bent.implant);
    const glm::vec3& marker = dragged.armMarkers[0].position;
    CHECK(glm::distance(bent.implant->rings[3].centre, marker) < 0.5f * glm::distance(end, marker));
}

TEST_CASE(
    "a threshold typed into the Bone threshold slider keeps the plan's plate, moved onto the new surface")
{
    if (!canDriveX()) {
        return;
    }
    auto folder = test::scratchDir("viewer_threshold");
    std::filesystem::path planPath = saveBallPlan(folder / "ball.inr");
    const PlannedPlate top = topPlate();
    const glm::vec3 centre = ballCentre;

    // Where the panel's Bone threshold slider is at 1000x700 with one kept
    // plate and no current one (the panel's layout: re-measure it on a
    // screenshot when the panel changes).
    const glm::ivec2 slider(105, 526);
    REQUIRE(drive("drive_threshold.sh", quoted(planPath) + " 1000x700 " + std::to_string(slider.x) + " " +
                                            std::to_string(slider.y) + " 4 " + quoted(folder)) == 0);

    auto saved = loadPlan(planPath);
    REQUIRE(saved.ok());
    CHECK(saved->meshIso == 4.0f);
    REQUIRE(saved->plates.size() == 1);
    const PlannedPlate& moved = saved->plates[0];
    CHECK(moved.kept);
    CHECK(glm::distance(moved.centre, centre) == doctest::Approx(14.0f).epsilon(0.02)); // radius 18 - 4
    CHECK(degreesBetween(moved.centre - centre, top.centre - centre) < 1.0f);
    CHECK(degreesBetween(moved.direction, top.direction) < 1.0f);
}

TEST_CASE("another CT volume opened and cancelled with Esc leaves the plan; Enter opens it")
{
    if (!canDriveX()) {
        return;
    }
    auto folder = test::scratchDir("viewer_open_cancel");
    std::filesystem::path planPath = saveBallPlan(folder / "ball.inr");
    const PlannedPlate top = topPlate();
    std::filesystem::path other = folder / "other.inr";
    test::writeFloatInr(other, ballVolume(12.0f));

    // The panel's Open field and button at 1000x700 with one kept plate (re-measure
    // them on a screenshot when the panel changes).
    const glm::ivec2 field(105, 578), button(277, 578);
    std::filesystem::path newPlan = folder / "other_plan.json"; // the default beside a newly opened bone
    REQUIRE(drive("drive_open_cancel.sh", quoted(planPath) + " 1000x700 " + std::to_string(field.x) + " " +
                                              std::to_string(field.y) + " " + std::to_string(button.x) + " " +
                                              std::to_string(button.y) + " " + quoted(other) + " " +
                                              quoted(newPlan) + " " + quoted(folder)) == 0);

    // Cancelled: the same bone, threshold and plate.
    auto kept = loadPlan(folder / "after_cancel.json");
    REQUIRE(kept.ok());
    CHECK(kept->meshPath.filename() == "ball.inr");
    CHECK(kept->meshIso == 0.0f);
    REQUIRE(kept->plates.size() == 1);
    CHECK(kept->plates[0].kept);
    CHECK(glm::distance(kept->plates[0].centre, top.centre) < 0.5f);

    // Opened: the other volume at its suggested threshold (the middle of its values), a new plan.
    auto opened = loadPlan(newPlan);
    REQUIRE(opened.ok());
    CHECK(opened->meshPath.filename() == "other.inr");
    CHECK(opened->plates.empty());
    const IsoRange range = isoRange(ballVolume(12.0f));
    REQUIRE(opened->meshIso.has_value());
    CHECK(*opened->meshIso == doctest::Approx(range.suggested).epsilon(1e-3));
}

TEST_CASE("the file browser opens a folder itself as a DICOM series when no file is named")
{
    if (!canDriveX()) {
        return;
    }
    auto folder = test::scratchDir("viewer_browse_folder");
    std::filesystem::path planPath = saveBallPlan(folder / "ball.inr");

    // At 1000x700: the Open field's browse button, and the browser's name field and
    // Open button (re-measure them on a screenshot when the panel or browser changes).
    REQUIRE(drive("drive_browse_folder.sh",
                  quoted(planPath) + " 1000x700 219 578 400 520 282 545 " + quoted(folder)) == 0);
    // The folder holds no DICOM slices: opening it says so, naming the folder.
    std::ifstream log(folder / "viewer.log");
    std::string said((std::istreambuf_iterator<char>(log)), std::istreambuf_iterator<char>());
    INFO("the viewer said: " << said);
    CHECK(said.find("DICOM series '" + folder.string() + "'") != std::string::npos);
    CHECK(said.find("ball.inr") == std::string::npos); // not the file named before the name was cleared
}

TEST_CASE("closing the window with an unsaved plate asks: save and quit, or quit without saving")
{
    if (!canDriveX()) {
        return;
    }
    if (std::string(PLATEFIT_WM_CLOSE).empty()) {
        MESSAGE("skipped: built without Xlib (Debian package libx11-dev) to close the window");
        return;
    }
    auto folder = test::scratchDir("viewer_close");
    const CoronalBox box(folder);
    const std::filesystem::path plan = folder / "box_plan.json"; // the viewer's default path
    // The prompt's buttons at 1000x700: its top is at 35% of the window (re-measure them on a
    // screenshot when it changes).
    const std::string common =
        "'" + std::string(PLATEFIT_WM_CLOSE) + "' " + quoted(box.file) + " 0,-20,0 1000x700 ";

    REQUIRE(drive("drive_close.sh", common + "357 305 " + quoted(folder)) == 0); // Save plan and quit
    auto saved = loadPlan(plan);
    REQUIRE(saved.ok());
    REQUIRE(saved->plates.size() == 1);
    CHECK(glm::distance(saved->plates[0].centre, glm::vec3(0.0f, -20.0f, 0.0f)) < 1e-3f);

    std::filesystem::remove(plan);
    REQUIRE(drive("drive_close.sh", common + "535 305 " + quoted(folder)) == 0); // Quit without saving
    CHECK_FALSE(std::filesystem::exists(plan));
}

} // namespace platefit
