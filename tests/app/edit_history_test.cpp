// Undo and redo: every kind of edit undone gives back the plan JSON as it was
// before it and redone the JSON after it; a burst of wheel notches is one
// step, a drag is one step, a step that changed nothing is none; at least 100
// steps; a threshold change undone brings back the old surface itself; a
// worker result for an undone revision is never taken for a later edit.
#include <doctest/doctest.h>

#include <functional>
#include <string>

#include "app/model/edit_history.h"
#include "app_fixtures.h"
#include "support/synthetic_volumes.h"
#include "support/test_files.h"

namespace platefit {
namespace {

using test::planOnPlane;
using test::planText;
using Clock = EditHistory::Clock;

Clock::time_point at(double seconds)
{
    return Clock::time_point{} +
           std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(seconds));
}

// The current plate's baseline is the one its plan traces (the view shows what is planned).
void checkBaselineFollowsPlan(const AppState& state)
{
    const PlateSlot& current = state.current();
    if (!current.placed) {
        return;
    }
    const PlateGeometry traced = computePlate(*state.bone().surface, state.catalog(), current.planned, false);
    const auto& shown = current.geometry.baseline.samples;
    REQUIRE(shown.size() == traced.baseline.samples.size());
    for (std::size_t i = 0; i < shown.size(); ++i) {
        CHECK(glm::distance(shown[i].p, traced.baseline.samples[i].p) < 1e-5f);
    }
}

struct KindOfEdit {
    EditKind kind;
    std::function<void(AppState&)> change;
};

} // namespace

TEST_CASE("each kind of edit undone gives back the plan JSON before it, redone the JSON after it")
{
    const auto folder = test::scratchDir("edit_history_kinds");
    const std::vector<KindOfEdit> edits = {
        {EditKind::Place,
         [](AppState& s) {
             REQUIRE(s.placeAt({30.0f, -25.0f, 0.0f}).ok());
         }},
        {EditKind::Turn, [](AppState& s) { s.turn(5.0f); }},
        {EditKind::MarkerDrag,
         [](AppState& s) {
             for (int frame = 1; frame <= 5;
                  ++frame) { // a drag: the marker follows the cursor frame by frame
                 s.moveMarker(-8.0f, s.current().planned.centre + glm::vec3(-8.0f, 0.6f * frame, 0.0f));
             }
         }},
        {EditKind::ResetMarkers, [](AppState& s) { s.resetMarkers(); }},
        {EditKind::PlateModel, [](AppState& s) { s.setArticle("M-4322"); }},
        {EditKind::Keep, [](AppState& s) { REQUIRE(s.keep()); }},
        {EditKind::Edit, [](AppState& s) { s.makeCurrent(0); }},
        {EditKind::Delete, [](AppState& s) { s.removeKept(0); }},
    };
    for (const KindOfEdit& edit : edits) {
        INFO("edit: " << editName(edit.kind));
        AppState state(test::builtinCatalog());
        planOnPlane(state, folder);
        EditHistory history;
        const std::string before = planText(state, folder / "plan.json");
        history.edit(edit.kind, state, at(10.0), edit.change);
        const std::string after = planText(state, folder / "plan.json");
        REQUIRE(after != before); // the edit changed the plan
        CHECK(history.undoSteps() == 1);
        CHECK(history.nextUndo() == edit.kind);

        REQUIRE(history.undo(state));
        CHECK(planText(state, folder / "plan.json") == before);
        checkBaselineFollowsPlan(state);
        CHECK(state.hasUnsavedChanges());
        CHECK(history.nextRedo() == edit.kind);
        REQUIRE(history.redo(state));
        CHECK(planText(state, folder / "plan.json") == after);
        checkBaselineFollowsPlan(state);
        REQUIRE(history.undo(state));
        CHECK(planText(state, folder / "plan.json") == before);
        CHECK_FALSE(history.undo(state)); // nothing before the first edit
        CHECK(planText(state, folder / "plan.json") == before);
    }
}

TEST_CASE("a burst of wheel notches is one step; a pause, another plate or an undo starts a new one")
{
    const auto folder = test::scratchDir("edit_history_burst");
    AppState state(test::builtinCatalog());
    planOnPlane(state, folder);
    EditHistory history;
    auto notch = [&](double seconds) {
        history.edit(EditKind::Turn, state, at(seconds), [](AppState& s) { s.turn(5.0f); });
    };
    const std::string aimed = planText(state, folder / "plan.json");
    notch(10.0);
    notch(10.15);
    notch(10.3);
    notch(10.9); // each within the burst of the one before
    CHECK(history.undoSteps() == 1);
    const std::string slipped = planText(state, folder / "plan.json");
    notch(12.5); // after a pause: the surgeon looked, then turned again
    CHECK(history.undoSteps() == 2);
    REQUIRE(history.undo(state));
    CHECK(planText(state, folder / "plan.json") == slipped);
    REQUIRE(history.undo(state));
    CHECK(planText(state, folder / "plan.json") == aimed); // the whole slip at once

    notch(20.0);
    REQUIRE(history.undo(state));
    notch(20.1); // just after an undo: a step of its own, not part of the undone one
    CHECK(history.undoSteps() == 1);

    REQUIRE(state.keep()); // another plate is current: its turns are its own step
    REQUIRE(state.placeAt({0.0f, 30.0f, 0.0f}).ok());
    history.clear();
    notch(30.0);
    const int plate = state.current().id;
    history.edit(EditKind::Edit, state, at(30.1), [](AppState& s) { s.makeCurrent(0); });
    REQUIRE(state.current().id != plate);
    notch(30.2);
    CHECK(history.undoSteps() == 3);
}

TEST_CASE("a drag is one step; an edit that changes nothing is none")
{
    const auto folder = test::scratchDir("edit_history_drag");
    AppState state(test::builtinCatalog());
    planOnPlane(state, folder);
    EditHistory history;
    const std::string before = planText(state, folder / "plan.json");
    history.begin(EditKind::MarkerDrag, state, at(1.0));
    CHECK(history.open());
    for (int frame = 1; frame <= 30; ++frame) {
        state.moveMarker(-8.0f, state.current().planned.centre + glm::vec3(-8.0f, 0.1f * frame, 0.0f));
    }
    history.end(state);
    CHECK_FALSE(history.open());
    CHECK(history.undoSteps() == 1);
    REQUIRE(history.undo(state));
    CHECK(planText(state, folder / "plan.json") == before);

    history.begin(EditKind::MarkerDrag, state, at(2.0)); // a click on a marker that is let go where it was
    history.end(state);
    history.edit(EditKind::PlateModel, state, at(3.0),
                 [&](AppState& s) { s.setArticle(s.current().planned.id); }); // the model it already has
    CHECK(history.undoSteps() == 0);
    CHECK(history.redoSteps() == 1); // and the undone drag can still be redone
}

TEST_CASE("at least 100 steps; beyond the limit the oldest go")
{
    const auto folder = test::scratchDir("edit_history_many");
    AppState state(test::builtinCatalog());
    REQUIRE(state.openBone(test::writePlane(folder)).ok());
    EditHistory history;
    const std::string empty = planText(state, folder / "plan.json");
    std::vector<std::string> plans;
    for (int i = 0; i < 150; ++i) {
        const glm::vec3 point{-30.0f + 0.4f * i, 0.3f * (i % 20), 0.0f};
        history.edit(EditKind::Place, state, at(i), [&](AppState& s) { REQUIRE(s.placeAt(point).ok()); });
        plans.push_back(planText(state, folder / "plan.json"));
    }
    CHECK(history.undoSteps() == 150);
    for (int i = 148; i >= 0; --i) {
        REQUIRE(history.undo(state));
        REQUIRE(planText(state, folder / "plan.json") == plans[static_cast<std::size_t>(i)]);
    }
    REQUIRE(history.undo(state));
    CHECK(planText(state, folder / "plan.json") == empty);
    CHECK(history.redoSteps() == 150);

    EditHistory bounded(5);
    for (int i = 0; i < 8; ++i) {
        const glm::vec3 point{2.0f * i, 0.0f, 0.0f};
        bounded.edit(EditKind::Place, state, at(200.0 + i),
                     [&](AppState& s) { REQUIRE(s.placeAt(point).ok()); });
    }
    CHECK(bounded.undoSteps() == 5);
    while (bounded.undo(state)) {
    }
    CHECK(glm::distance(state.current().planned.centre, glm::vec3(4.0f, 0.0f, 0.0f)) <
          1e-4f); // before the 4th
}

TEST_CASE("a threshold change undone brings back the old surface and the plates as they were")
{
    const auto folder = test::scratchDir("edit_history_threshold");
    // A ball of bone: the surface at threshold t is the sphere of radius 30 - t.
    const BoneVolume volume = test::boneVolume(test::sampleVolume(
        {81, 81, 81}, glm::vec3(1.0f), glm::vec3(-40.0f), glm::mat3(1.0f), test::ballField({}, 30.0f)));
    auto boneAt = [&](float iso) {
        auto bone = boneFromVolume(volume, {folder / "ball.inr", 1.0f, iso, 1, false});
        REQUIRE(bone.ok());
        return std::move(*bone);
    };
    AppState state(test::builtinCatalog());
    state.openBone(boneAt(5.0f));
    REQUIRE(state.placeAt({0.0f, -27.0f, 0.0f}).ok());
    REQUIRE(state.keep());
    REQUIRE(state.placeAt({4.0f, 0.0f, 26.0f}).ok());
    test::buildAll(state, true);
    const auto thick = state.bone().surface;
    const std::string before = planText(state, folder / "plan.json");
    EditHistory history;
    history.edit(EditKind::Threshold, state, at(1.0), [&](AppState& s) { s.replaceBone(boneAt(10.0f)); });
    const auto thin = state.bone().surface;
    const std::string after = planText(state, folder / "plan.json");
    REQUIRE(after != before);
    CHECK(state.toPlan().meshIso == 10.0f);

    REQUIRE(history.undo(state));
    CHECK(planText(state, folder / "plan.json") == before);
    CHECK(state.bone().surface == thick); // the surface itself, not one rebuilt
    checkBaselineFollowsPlan(state);
    // The shells built on the old surface come back with it: nothing to build again.
    CHECK(state.takeJobs(true).empty());
    CHECK_FALSE(state.building(true));
    REQUIRE(history.redo(state));
    CHECK(planText(state, folder / "plan.json") == after);
    CHECK(state.bone().surface == thin);

    // Threshold surfaces in a burst (a slider being dragged) are one step.
    history.clear();
    history.edit(EditKind::Threshold, state, at(5.0), [&](AppState& s) { s.replaceBone(boneAt(8.0f)); });
    history.edit(EditKind::Threshold, state, at(5.4), [&](AppState& s) { s.replaceBone(boneAt(7.0f)); });
    CHECK(history.undoSteps() == 1);
    REQUIRE(history.undo(state));
    CHECK(planText(state, folder / "plan.json") == after);
}

TEST_CASE("the steps hold a bounded number of other surfaces")
{
    const auto folder = test::scratchDir("edit_history_surfaces");
    const BoneVolume volume = test::boneVolume(test::sampleVolume(
        {41, 41, 41}, glm::vec3(1.0f), glm::vec3(-20.0f), glm::mat3(1.0f), test::ballField({}, 15.0f)));
    AppState state(test::builtinCatalog());
    auto bone = boneFromVolume(volume, {folder / "ball.inr", 1.0f, 0.0f, 1, false});
    REQUIRE(bone.ok());
    state.openBone(std::move(*bone));
    EditHistory history(EditHistory::defaultSteps, 3);
    for (int i = 1; i <= 6; ++i) {
        auto next = boneFromVolume(volume, {folder / "ball.inr", 1.0f, 0.5f * i, 1, false});
        REQUIRE(next.ok());
        history.edit(EditKind::Threshold, state, at(10.0 * i),
                     [&](AppState& s) { s.replaceBone(std::move(*next)); });
    }
    // Each step holds the surface before it; the shown one (threshold 3) is not counted.
    CHECK(history.undoSteps() == 3);
    while (history.undo(state)) {
    }
    CHECK(state.toPlan().meshIso == 1.5f); // the oldest step kept goes back to threshold 1.5
}

TEST_CASE("a worker result for an undone edit is never taken for a later one")
{
    const auto folder = test::scratchDir("edit_history_revisions");
    AppState state(test::builtinCatalog());
    REQUIRE(state.openBone(test::writePlane(folder)).ok());
    EditHistory history;
    history.edit(EditKind::Place, state, at(1.0), [](AppState& s) {
        REQUIRE(s.placeAt({0.0f, 0.0f, 0.0f}).ok());
    });
    auto first = state.takeJobs(true);
    REQUIRE(first.size() == 1);
    history.edit(EditKind::Place, state, at(2.0), [](AppState& s) {
        REQUIRE(s.placeAt({20.0f, 0.0f, 0.0f}).ok());
    });
    auto second = state.takeJobs(true);
    REQUIRE(second.size() == 1);
    REQUIRE(history.undo(state)); // back at (0, 0, 0): its build is wanted again
    auto again = state.takeJobs(true);
    REQUIRE(again.size() == 1);
    CHECK(again[0].revision == first[0].revision);
    // The same plate placed elsewhere: the build for (20, 0, 0) must not be taken for it.
    history.edit(EditKind::Place, state, at(3.0), [](AppState& s) {
        REQUIRE(s.placeAt({-20.0f, 5.0f, 0.0f}).ok());
    });
    CHECK_FALSE(state.acceptResult(second[0].id, second[0].revision, buildPlateJob(second[0].job)));
    CHECK_FALSE(state.acceptResult(first[0].id, first[0].revision, buildPlateJob(first[0].job)));
    test::buildAll(state, true);
    REQUIRE(state.current().implant);
    const glm::vec3 middle =
        boundingBox(state.current().implant->shell).centre(); // the shell's, where it was placed last
    CHECK(glm::distance(glm::vec2(middle), glm::vec2(-20.0f, 5.0f)) < 0.5f);
}

} // namespace platefit
