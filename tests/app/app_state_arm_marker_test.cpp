// A shaped plate's arm ends in the viewer's state: each arm end is drawn at
// its ring until dragged; a drag (begun and ended as the placement tool does)
// is one undo step that rebuilds the plate with that arm bent toward the
// marker; undo restores it; Reset markers, moving, turning and mirroring the
// plate drop the markers; a hole that ends no arm and a straight plate take none.
#include <doctest/doctest.h>

#include <glm/gtc/quaternion.hpp>

#include <algorithm>

#include "app/model/edit_history.h"
#include "app_fixtures.h"
#include "support/test_files.h"

namespace platefit {
namespace {

EditHistory::Clock::time_point now() { return EditHistory::Clock::now(); }

// Y5 placed on the flat bone at the origin along +x, built.
void placeY5(AppState& state, const std::filesystem::path& folder)
{
    REQUIRE(state.openBone(test::writePlane(folder)).ok());
    state.setArticle("Y5");
    REQUIRE(state.placeAt({0.0f, 0.0f, 0.0f}).ok());
    state.setAngle(0.0f);
    test::buildAll(state, true);
    REQUIRE(state.current().implant);
}

glm::vec3 ringCentre(const AppState& state, int hole)
{
    REQUIRE(state.current().implant);
    return state.current().implant->rings.at(std::size_t(hole)).centre;
}

} // namespace

TEST_CASE("dragging a Y5 arm's end rebuilds that arm toward it; undo restores the plate")
{
    const auto folder = test::scratchDir("app_state_arm_marker_drag");
    AppState state(test::builtinCatalog());
    placeY5(state, folder);
    // Until dragged, each arm end is drawn at its ring: Y5's holes 1, 4 and 5.
    const std::vector<ArmMarker> shown = state.armMarkers();
    REQUIRE(shown.size() == 3);
    for (const ArmMarker& marker : shown) {
        CHECK(marker.position == ringCentre(state, marker.hole));
    }
    const glm::vec3 end = ringCentre(state, 3), junction = ringCentre(state, 2);
    const glm::vec3 stem = ringCentre(state, 0);
    // The arm's end turned 6 degrees about the junction, in the bone's plane.
    const glm::vec3 target =
        junction + glm::angleAxis(glm::radians(6.0f), glm::vec3(0, 0, 1)) * (end - junction);

    EditHistory history;
    history.begin(EditKind::MarkerDrag, state, now());
    state.moveArmMarker(3, end + 0.5f * (target - end)); // the drag passes on its way
    state.moveArmMarker(3, target);
    history.end(state);
    REQUIRE(history.undoSteps() == 1);
    CHECK(history.nextUndo() == EditKind::MarkerDrag);
    REQUIRE(state.current().planned.armMarkers.size() == 1);
    CHECK(state.current().planned.armMarkers[0].hole == 3);
    CHECK(state.current().planned.armMarkers[0].position == target);
    CHECK(state.hasEditedMarkers());
    CHECK(state.toPlan().plates.back().armMarkers == state.current().planned.armMarkers);

    test::buildAll(state, true);
    CHECK(glm::distance(ringCentre(state, 3), target) < 0.1f);
    CHECK(glm::distance(ringCentre(state, 3), end) > 0.5f);
    CHECK(glm::distance(ringCentre(state, 0), stem) < 1e-3f); // the other arms stay
    const auto dragged = state.armMarkers();
    CHECK(std::count_if(dragged.begin(), dragged.end(),
                        [&](const ArmMarker& m) { return m.hole == 3 && m.position == target; }) == 1);

    REQUIRE(history.undo(state));
    CHECK(state.current().planned.armMarkers.empty());
    test::buildAll(state, true);
    CHECK(glm::distance(ringCentre(state, 3), end) < 1e-3f);
    REQUIRE(history.redo(state));
    CHECK(state.current().planned.armMarkers.size() == 1);

    // Reset markers drops them, as one step of its own.
    history.edit(EditKind::ResetMarkers, state, now(), [](AppState& s) { s.resetMarkers(); });
    CHECK(state.current().planned.armMarkers.empty());
    CHECK_FALSE(state.hasEditedMarkers());
}

TEST_CASE("moving, turning or mirroring a shaped plate drops its arm markers")
{
    const auto folder = test::scratchDir("app_state_arm_marker_clear");
    AppState state(test::builtinCatalog());
    placeY5(state, folder);
    const glm::vec3 near = ringCentre(state, 4) + glm::vec3(0.3f, 0.0f, 0.0f);

    state.moveArmMarker(4, near);
    REQUIRE(state.current().planned.armMarkers.size() == 1);
    REQUIRE(state.placeAt({1.0f, 0.0f, 0.0f}).ok());
    CHECK(state.current().planned.armMarkers.empty());

    state.moveArmMarker(4, near);
    REQUIRE(state.current().planned.armMarkers.size() == 1);
    state.turn(5.0f);
    CHECK(state.current().planned.armMarkers.empty());

    state.setArticle("L4-left");
    const std::vector<int> ends = armEndHoles(state.currentSpec()->layout);
    REQUIRE_FALSE(ends.empty());
    state.moveArmMarker(ends.front(), near);
    REQUIRE(state.current().planned.armMarkers.size() == 1);
    REQUIRE(state.mirrorPlate().ok());
    CHECK(state.current().planned.armMarkers.empty());
}

TEST_CASE("a hole that ends no arm, and a straight plate, take no arm marker")
{
    const auto folder = test::scratchDir("app_state_arm_marker_refused");
    AppState state(test::builtinCatalog());
    placeY5(state, folder);
    const std::uint64_t edits = state.editCount();
    state.moveArmMarker(2, {1.0f, 1.0f, 0.0f}); // the junction
    state.moveArmMarker(1, {1.0f, 1.0f, 0.0f}); // the stem's middle
    state.moveArmMarker(7, {1.0f, 1.0f, 0.0f}); // no such hole
    CHECK(state.current().planned.armMarkers.empty());
    CHECK(state.editCount() == edits);

    state.setArticle("M-4138");
    state.moveArmMarker(0, {1.0f, 1.0f, 0.0f});
    CHECK(state.current().planned.armMarkers.empty());
    CHECK(state.armMarkers().empty());
}

} // namespace platefit
