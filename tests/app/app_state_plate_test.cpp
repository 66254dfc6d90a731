// The current plate's model and compression bend in the viewer's state: the
// offset is clamped to its range, undone and redone as one step, and sends the
// plate to the worker again; Mirror swaps an L plate for the other side's with
// its centre, aim and offset, and refuses a plate without a mirror image; a
// shaped plate takes no dragged markers.
#include <doctest/doctest.h>

#include <cmath>
#include <limits>

#include "app/model/edit_history.h"
#include "app_fixtures.h"
#include "support/test_files.h"

namespace platefit {
namespace {

using test::builtinCatalog;
using test::writePlane;

EditHistory::Clock::time_point now() { return EditHistory::Clock::now(); }

bool submitted(AppState& state, int id)
{
    for (const PlateJobTicket& ticket : state.takeJobs(true)) {
        if (ticket.id == id) {
            return true;
        }
    }
    return false;
}

} // namespace

TEST_CASE("the offset off the bone is one undo step, marks the plan changed and is built again")
{
    const auto folder = test::scratchDir("app_state_offset");
    AppState state(builtinCatalog());
    REQUIRE(state.openBone(writePlane(folder)).ok());
    REQUIRE(state.placeAt({0.0f, 0.0f, 0.0f}).ok());
    CHECK(state.current().planned.offsetMm == 0.0f);
    test::buildAll(state, true);
    CHECK_FALSE(submitted(state, state.current().id)); // built: nothing to hand out

    EditHistory history;
    const std::uint64_t revision = state.current().revision;
    const glm::vec3 centre = state.current().planned.centre;
    history.edit(EditKind::Offset, state, now(), [](AppState& s) { s.setOffset(1.25f); });
    CHECK(state.current().planned.offsetMm == doctest::Approx(1.25f));
    CHECK(state.current().revision > revision);
    CHECK(state.hasUnsavedChanges());
    CHECK(state.current().planned.centre == centre); // a bend, not a move
    CHECK(state.toPlan().plates.back().offsetMm == doctest::Approx(1.25f));
    CHECK(submitted(state, state.current().id));
    REQUIRE(history.undoSteps() == 1);
    CHECK(history.nextUndo() == EditKind::Offset);
    CHECK(std::string(editName(EditKind::Offset)) == "offset");

    REQUIRE(history.undo(state));
    CHECK(state.current().planned.offsetMm == 0.0f);
    REQUIRE(history.redo(state));
    CHECK(state.current().planned.offsetMm == doctest::Approx(1.25f));
}

TEST_CASE("an offset out of range is clamped to 0..2 mm; one that is not a number changes nothing")
{
    const auto folder = test::scratchDir("app_state_offset_range");
    AppState state(builtinCatalog());
    REQUIRE(state.openBone(writePlane(folder)).ok());
    REQUIRE(state.placeAt({0.0f, 0.0f, 0.0f}).ok());
    state.setOffset(5.0f);
    CHECK(state.current().planned.offsetMm == 2.0f);
    state.setOffset(-1.0f);
    CHECK(state.current().planned.offsetMm == 0.0f);
    state.setOffset(0.5f);
    const std::uint64_t edits = state.editCount();
    state.setOffset(std::numeric_limits<float>::quiet_NaN());
    state.setOffset(std::numeric_limits<float>::infinity());
    state.setOffset(0.5f); // the same value: no edit
    CHECK(state.editCount() == edits);
    CHECK(state.current().planned.offsetMm == 0.5f);

    // A drag that ends where it began is no undo step.
    EditHistory history;
    history.edit(EditKind::Offset, state, now(), [](AppState& s) { s.setOffset(0.5f); });
    CHECK(history.undoSteps() == 0);
}

TEST_CASE("a straight plate has no mirror image: Mirror changes nothing and says why")
{
    const auto folder = test::scratchDir("app_state_mirror_straight");
    AppState state(builtinCatalog());
    REQUIRE(state.openBone(writePlane(folder)).ok());
    REQUIRE(state.placeAt({0.0f, 0.0f, 0.0f}).ok());
    const std::string id = state.current().planned.id;
    REQUIRE(state.currentSpec() != nullptr);
    CHECK(state.currentSpec()->id == id);
    EditHistory history;
    Status done = Done{};
    history.edit(EditKind::Mirror, state, now(), [&](AppState& s) { done = s.mirrorPlate(); });
    REQUIRE_FALSE(done.ok());
    CHECK(done.error() == id + " has no mirror image in the catalog");
    CHECK(state.current().planned.id == id);
    CHECK(history.undoSteps() == 0);
}

TEST_CASE("Mirror swaps an L plate for the other side's, keeping its centre, aim and offset")
{
    auto catalog = builtinCatalog();
    const PlateSpec* left = catalog->find("L4-left");
    if (left == nullptr || catalog->mirrorOf(*left) == nullptr) {
        MESSAGE("skipped: the built-in catalog has no L4-left with a mirror image yet");
        return;
    }
    const std::string right = catalog->mirrorOf(*left)->id;
    const auto folder = test::scratchDir("app_state_mirror_l");
    AppState state(catalog);
    REQUIRE(state.openBone(writePlane(folder)).ok());
    state.setArticle(left->id);
    REQUIRE(state.placeAt({0.0f, 0.0f, 0.0f}).ok());
    state.setAngle(40.0f);
    state.setOffset(1.0f);
    const PlannedPlate before = state.current().planned;

    EditHistory history;
    Status done = Done{};
    history.edit(EditKind::Mirror, state, now(), [&](AppState& s) { done = s.mirrorPlate(); });
    REQUIRE(done.ok());
    const PlannedPlate& after = state.current().planned;
    CHECK(after.id == right);
    CHECK(after.centre == before.centre);
    CHECK(after.direction == before.direction);
    CHECK(after.offsetMm == before.offsetMm);
    CHECK(submitted(state, state.current().id));

    REQUIRE(history.undo(state));
    CHECK(state.current().planned.id == left->id);
    REQUIRE(history.redo(state));
    CHECK(state.current().planned.id == right);
    REQUIRE(state.mirrorPlate().ok()); // and back
    CHECK(state.current().planned.id == left->id);

    // Its baseline markers are a straight plate's: a drag on a shaped plate is ignored.
    const std::uint64_t edits = state.editCount();
    state.moveMarker(3.0f, before.centre + glm::vec3(3.0f, 2.0f, 0.0f));
    CHECK(state.current().planned.markers.empty());
    CHECK(state.editCount() == edits);
}

TEST_CASE("a straight plate keeps taking dragged markers")
{
    const auto folder = test::scratchDir("app_state_marker_straight");
    AppState state(builtinCatalog());
    REQUIRE(state.openBone(writePlane(folder)).ok());
    REQUIRE(state.placeAt({0.0f, 0.0f, 0.0f}).ok());
    REQUIRE(state.currentSpec()->straight());
    state.moveMarker(6.0f, state.current().planned.centre + glm::vec3(6.0f, 3.0f, 0.0f));
    CHECK(state.current().planned.markers.size() == 1);
}

} // namespace platefit
