// Taking work back and not losing it, under real X events (xdotool): three
// edits undone (Ctrl+Z twice and the Undo button) give back, byte for byte,
// the plan JSON saved before each, and redone (Ctrl+Shift+Z, Ctrl+Y, the Redo
// button) the JSON after each; a viewer killed with SIGKILL after Keep is
// started again, restores the autosave and finds the plates as they were;
// opening another plan with an unsaved plate asks first (Cancel keeps the
// plate, Open without saving opens the other). Skips when xdotool or Xvfb is missing.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include <glm/glm.hpp>

#include "mesh/mesh_io.h"
#include "planning/plan/plan.h"
#include "support/test_files.h"
#include "viewer_drive.h"

namespace platefit {
namespace {

using test::canDriveX;
using test::CoronalBox;
using test::degreesBetween;
using test::drive;
using test::fileText;
using test::pixelArguments;
using test::quoted;

// The Undo and Redo buttons at the top right of the panel (where they are with
// the panel's scroll bar and without), and the restore prompt's Restore
// button, at 1000x700 (re-measure them on a screenshot when the panel or the
// prompt changes).
const glm::ivec2 undoButton(242, 17), redoButton(298, 17), restoreButton(398, 335);

} // namespace

TEST_CASE("three edits undone give back the plan before each; redone, the plan after each")
{
    if (!canDriveX()) {
        return;
    }
    auto folder = test::scratchDir("viewer_undo");
    const CoronalBox box(folder);
    const glm::vec3 target{20.0f, -20.0f, 10.0f}; // where the next plate is placed, on the front face
    const std::filesystem::path plan = folder / "box_plan.json"; // the viewer's default path
    REQUIRE(drive("drive_undo.sh", quoted(box.file) + " 0,-20,0 " + test::driveSize() + " " +
                                       pixelArguments(box.pixel(target)) + " " + pixelArguments(undoButton) +
                                       " " + pixelArguments(redoButton) + " " + quoted(plan) + " " +
                                       quoted(folder)) == 0);

    // The edits did what they say, from the geometry of the box.
    auto start = loadPlan(folder / "start.json");
    auto turned = loadPlan(folder / "turned.json");
    auto kept = loadPlan(folder / "kept.json");
    auto placed = loadPlan(folder / "placed.json");
    REQUIRE(start.ok());
    REQUIRE(turned.ok());
    REQUIRE(kept.ok());
    REQUIRE(placed.ok());
    REQUIRE(start->plates.size() == 1);
    REQUIRE(turned->plates.size() == 1);
    CHECK(std::abs(degreesBetween(turned->plates[0].direction, start->plates[0].direction) -
                   2.0f * test::wheelStepDegrees) < 0.2f);
    REQUIRE(kept->plates.size() == 1); // the new current plate has no centre yet
    CHECK(kept->plates[0].kept);
    REQUIRE(placed->plates.size() == 2);
    CHECK(glm::distance(placed->plates[1].centre, target) < 1.0f);

    // Each undo gives back the plan before the edit, byte for byte: the two
    // notches were one step (a burst), so the third undo reaches the start.
    CHECK(fileText(folder / "undo1.json") == fileText(folder / "kept.json"));
    CHECK(fileText(folder / "undo2.json") == fileText(folder / "turned.json"));
    CHECK(fileText(folder / "undo3.json") == fileText(folder / "start.json"));
    CHECK(fileText(folder / "redo1.json") == fileText(folder / "turned.json"));
    CHECK(fileText(folder / "redo2.json") == fileText(folder / "kept.json"));
    CHECK(fileText(folder / "redo3.json") == fileText(folder / "placed.json"));
}

TEST_CASE(
    "a viewer killed after an edit is started again, restores its autosave and finds the plates as they were")
{
    if (!canDriveX()) {
        return;
    }
    auto folder = test::scratchDir("viewer_crash_restore");
    const CoronalBox box(folder);
    const glm::vec3 target{-12.0f, -20.0f, 8.0f};                             // on the front face
    const std::filesystem::path plan = folder / "box_plan.json";              // the viewer's default path
    const std::filesystem::path autosave = folder / "box_plan.autosave.json"; // before a first save
    REQUIRE(drive("drive_crash_restore.sh", quoted(box.file) + " " + test::driveSize() + " " +
                                                pixelArguments(box.pixel(target)) + " " + quoted(autosave) +
                                                " " + pixelArguments(restoreButton) + " " + quoted(plan) +
                                                " " + quoted(folder)) == 0);

    // The plate as the killed viewer had it: kept, where it was clicked, turned by two wheel steps in the
    // face.
    auto restored = loadPlan(plan);
    REQUIRE(restored.ok());
    REQUIRE(restored->plates.size() == 1); // the new current plate after Keep has no centre
    const PlannedPlate& plate = restored->plates[0];
    CHECK(plate.kept);
    CHECK(glm::distance(plate.centre, target) < 1.0f);
    CHECK(std::abs(glm::dot(plate.direction, glm::vec3(0.0f, 1.0f, 0.0f))) < 1e-3f);
    // From a new plate's direction, +x, kept when it is placed on the face.
    const float turnedBy = degreesBetween(plate.direction, glm::vec3(1.0f, 0.0f, 0.0f));
    CHECK(std::abs(turnedBy - 2.0f * test::wheelStepDegrees) < 0.2f);
    // The same plan, byte for byte, as the autosave the viewer wrote before it was killed...
    CHECK(fileText(plan) == fileText(folder / "autosave.json"));
    // ...and the save that followed removed the autosave.
    CHECK_FALSE(std::filesystem::exists(autosave));
}

TEST_CASE("opening another plan with an unsaved plate asks first: Cancel keeps it, Open without saving opens")
{
    if (!canDriveX()) {
        return;
    }
    auto folder = test::scratchDir("viewer_open_prompt");
    const CoronalBox box(folder);
    // The plan the Open plan button opens (the plan field's default path): another plate on the box.
    Plan other;
    other.meshPath = box.file;
    PlannedPlate plate;
    plate.id = "M-4322";
    plate.centre = {10.0f, -20.0f, -10.0f};
    plate.kept = true;
    other.plates = {plate};
    const std::filesystem::path plan = folder / "box_plan.json";
    REQUIRE(savePlan(other, plan).ok());
    const std::filesystem::path exported = folder / "box_plates.stl";

    // At 1000x900 (no panel scrolling with the current plate's fit shown): the
    // panel's Open plan button and the prompt's Cancel and Open without saving
    // (re-measure them on a screenshot when the panel or the prompt changes).
    REQUIRE(drive("drive_open_prompt.sh", quoted(box.file) + " 0,-20,0 1000x900 250 844 677 375 535 375 " +
                                              quoted(plan) + " " + quoted(exported) + " " + quoted(folder)) ==
            0);

    // Cancelled: the unsaved M-4138 at (0, -20, 0) was still the plan that was exported.
    auto plates = loadMesh(exported);
    REQUIRE(plates.ok());
    REQUIRE_FALSE(plates->mesh.positions.empty());
    for (const glm::vec3& p : plates->mesh.positions) {
        REQUIRE(glm::distance(p, glm::vec3(0.0f, -20.0f, 0.0f)) < 15.0f); // 23 mm long: not the 35 mm one
    }
    // Opened without saving: the other plan, as it was.
    auto opened = loadPlan(plan);
    REQUIRE(opened.ok());
    REQUIRE(opened->plates.size() == 1);
    CHECK(opened->plates[0].id == "M-4322");
    CHECK(glm::distance(opened->plates[0].centre, plate.centre) < 1e-3f);
}

} // namespace platefit
