// Fracture lines in the viewer's state: drawn a point at a time on a flat bone
// (a point off the bone or twice the same one refused), ended, a point taken
// back, deleted with the plates' lines renumbered; a plate placed across a line
// (perpendicular to it, on it, centred on a slot under it) and the second plate
// of the pair; and each of these edits undone and redone, comparing plan JSON.
#include <doctest/doctest.h>

#include <cmath>
#include <functional>
#include <string>

#include "app/model/app_state.h"
#include "app/model/edit_history.h"
#include "app_fixtures.h"
#include "mesh/mesh_io.h"
#include "support/synthetic_surfaces.h"
#include "support/test_files.h"

namespace platefit {
namespace {

using test::buildAll;
using test::builtinCatalog;
using test::planText;

// The flat bone (z = 0, 100 mm) with a line drawn along +y at x = 0, from y = -30 to y = 30.
void lineOnPlane(AppState& state, const std::filesystem::path& folder)
{
    REQUIRE(state.openBone(test::writePlane(folder)).ok());
    REQUIRE(state.addFracturePoint({0.0f, -30.0f, 0.0f}).ok());
    REQUIRE(state.addFracturePoint({0.0f, 30.0f, 0.0f}).ok());
    REQUIRE(state.endFractureLine().ok());
}

// The angle of the plate's direction to the bone's plane +y line, folded into 0..90 degrees.
float degreesFromPerpendicular(const glm::vec3& direction)
{
    return glm::degrees(std::asin(std::abs(glm::normalize(direction).y)));
}

} // namespace

TEST_CASE("a fracture line is drawn a point at a time, a point taken back, ended and deleted")
{
    auto folder = test::scratchDir("app_state_fracture_draw");
    AppState state(builtinCatalog());
    CHECK_FALSE(state.addFracturePoint({0.0f, 0.0f, 0.0f}).ok()); // no bone yet
    REQUIRE(state.openBone(test::writePlane(folder)).ok());
    CHECK_FALSE(state.drawnLine());
    CHECK_FALSE(state.endFractureLine().ok());
    CHECK_FALSE(state.removeFracturePoint());

    REQUIRE(state.addFracturePoint({0.0f, -30.0f, 0.2f}).ok()); // snapped onto the bone
    REQUIRE(state.fractures().size() == 1);
    CHECK(state.drawnLine() == std::size_t(0));
    CHECK(state.fractures()[0].points[0].z == doctest::Approx(0.0f).epsilon(1e-4));
    CHECK_FALSE(state.endFractureLine().ok()); // one point is not a line

    const std::uint64_t edits = state.editCount();
    CHECK_FALSE(state.addFracturePoint({0.0f, -30.0f, 0.0f}).ok()); // the same point again
    CHECK_FALSE(state.addFracturePoint({0.0f, 0.0f, 60.0f}).ok());  // far off the bone
    CHECK(state.editCount() == edits);
    CHECK(state.fractures()[0].points.size() == 1);

    REQUIRE(state.addFracturePoint({0.0f, 0.0f, 0.0f}).ok());
    REQUIRE(state.addFracturePoint({10.0f, 30.0f, 0.0f}).ok());
    CHECK(state.fractures()[0].points.size() == 3);
    REQUIRE(state.tracedLines().size() == 1);
    // Traced on the bone: 30 mm straight, then the 31.6 mm stretch to (10, 30).
    CHECK(state.tracedLines()[0].length() == doctest::Approx(30.0f + std::sqrt(1000.0f)).epsilon(0.01));
    REQUIRE(state.removeFracturePoint());
    CHECK(state.fractures()[0].points.size() == 2);
    CHECK(state.tracedLines()[0].length() == doctest::Approx(30.0f).epsilon(0.01));
    REQUIRE(state.endFractureLine().ok());
    CHECK_FALSE(state.drawnLine());
    CHECK(state.editCount() > edits);

    // The next point starts a second line; taking back its only point removes it.
    REQUIRE(state.addFracturePoint({20.0f, 0.0f, 0.0f}).ok());
    CHECK(state.fractures().size() == 2);
    CHECK(state.drawnLine() == std::size_t(1));
    REQUIRE(state.removeFracturePoint());
    CHECK(state.fractures().size() == 1);
    CHECK_FALSE(state.drawnLine());

    state.removeFracture(0);
    CHECK(state.fractures().empty());
    CHECK(state.tracedLines().empty());
    CHECK(state.hasBone());
}

TEST_CASE("turning the Fracture tool off ends a drawn line of two points, and removes one of a single point")
{
    auto folder = test::scratchDir("app_state_fracture_stop");
    AppState state(builtinCatalog());
    REQUIRE(state.openBone(test::writePlane(folder)).ok());
    CHECK(state.stopDrawingLine() == AppState::StoppedLine::None);

    REQUIRE(state.addFracturePoint({0.0f, -30.0f, 0.0f}).ok());
    REQUIRE(state.addFracturePoint({0.0f, 30.0f, 0.0f}).ok());
    CHECK(state.stopDrawingLine() == AppState::StoppedLine::Ended);
    CHECK_FALSE(state.drawnLine());
    REQUIRE(state.fractures().size() == 1);
    CHECK(state.fractures()[0].points.size() == 2);
    REQUIRE(state.tracedLines().size() == 1);
    CHECK(state.tracedLines()[0].length() == doctest::Approx(60.0f).epsilon(0.01));

    // The next point starts a second line; stopped at one point, it is gone and the first stays.
    REQUIRE(state.addFracturePoint({20.0f, 0.0f, 0.0f}).ok());
    REQUIRE(state.fractures().size() == 2);
    CHECK(state.stopDrawingLine() == AppState::StoppedLine::Removed);
    CHECK_FALSE(state.drawnLine());
    REQUIRE(state.fractures().size() == 1);
    CHECK(state.fractures()[0].points.size() == 2);
    CHECK(state.stopDrawingLine() == AppState::StoppedLine::None);
}

TEST_CASE("an Alt+click near a line places the plate across it, perpendicular and on it")
{
    auto folder = test::scratchDir("app_state_fracture_across");
    AppState state(builtinCatalog());
    lineOnPlane(state, folder);
    CHECK(state.fractureNear({15.0f, 5.0f, 0.0f}) == std::nullopt); // 15 mm away: out of reach
    REQUIRE(state.fractureNear({4.0f, 5.0f, 0.0f}) == std::size_t(0));
    state.setAngle(20.0f); // an unplaced plate keeps its aim; placing across aims it anew
    REQUIRE(state.placeAcross(0, {4.0f, 5.0f, 0.0f}).ok());
    const PlateSlot& current = state.current();
    CHECK(current.placed);
    CHECK(current.planned.across == 0);
    CHECK(glm::distance(current.planned.centre, glm::vec3(0.0f, 5.0f, 0.0f)) < 0.05f);
    CHECK(degreesFromPerpendicular(current.planned.direction) < 0.5f);
    CHECK(current.planned.shift == 0.0f); // no gap under it

    state.turn(10.0f); // the wheel still turns it; it still crosses the line
    CHECK(degreesFromPerpendicular(current.planned.direction) == doctest::Approx(10.0f).epsilon(0.01));
    CHECK(current.planned.across == 0);
    buildAll(state, true);
    REQUIRE(current.built);
    REQUIRE(current.built->fit);
    REQUIRE(current.built->fit->fracture);
    CHECK(current.built->fit->fracture->left == 2); // M-4138: two holes each side
    CHECK(current.built->fit->fracture->right == 2);

    REQUIRE(state.placeAt({30.0f, 5.0f, 0.0f}).ok()); // placed as before: it crosses no line
    CHECK_FALSE(current.planned.across);
    CHECK_FALSE(state.placeAcross(3, {0.0f, 5.0f, 0.0f}).ok());
}

TEST_CASE("a plate placed across a line along a slot is centred on the slot")
{
    auto folder = test::scratchDir("app_state_fracture_slot");
    AppState state(builtinCatalog());
    const std::filesystem::path bone = folder / "slot.stl";
    REQUIRE(writeStl(bone, test::slotPlaneMesh(100.0f, 1.5f, 0.5f)).ok());
    REQUIRE(state.openBone(bone).ok());
    state.setArticle("M-4320");
    // Along the slot's right edge (x = 1.5), the bone nearest the slot's middle.
    REQUIRE(state.addFracturePoint({1.6f, -30.0f, 0.0f}).ok());
    REQUIRE(state.addFracturePoint({1.6f, 30.0f, 0.0f}).ok());
    REQUIRE(state.placeAcross(0, {4.0f, 0.0f, 0.0f}).ok());
    buildAll(state, true);
    const PlateSlot& current = state.current();
    REQUIRE(current.built);
    REQUIRE(current.built->implant);
    const auto& rings = current.built->implant->rings;
    REQUIRE(rings.size() == 4);
    // Its two middle holes (12 mm apart) either side of the slot, their middle on the slot's.
    CHECK(std::abs(0.5f * (rings[1].centre.x + rings[2].centre.x)) < 0.3f);
    CHECK(std::abs(rings[1].centre.x - rings[2].centre.x) == doctest::Approx(12.0f).epsilon(0.02));
}

TEST_CASE("Add parallel plate keeps the plate and places the second one along the line")
{
    auto folder = test::scratchDir("app_state_fracture_parallel");
    AppState state(builtinCatalog());
    lineOnPlane(state, folder);
    CHECK_FALSE(state.addParallelPlate(10.0f).ok()); // no plate across a line yet
    REQUIRE(state.placeAcross(0, {2.0f, 5.0f, 0.0f}).ok());
    const glm::vec3 first = state.current().planned.centre;

    const std::string before = planText(state, folder / "plan.json");
    CHECK_FALSE(state.addParallelPlate(30.0f).ok()); // y = 35: past the line's last point (y = 30)
    CHECK(planText(state, folder / "plan.json") == before);

    REQUIRE(state.addParallelPlate(-10.0f).ok()); // toward the first point (y = -30)
    REQUIRE(state.kept().size() == 1);
    CHECK(glm::distance(state.kept()[0].planned.centre, first) < 1e-4f);
    const PlannedPlate& second = state.current().planned;
    CHECK(state.current().placed);
    CHECK_FALSE(second.kept);
    CHECK(second.id == state.kept()[0].planned.id);
    CHECK(second.across == 0);
    CHECK(glm::distance(second.centre, first - glm::vec3(0.0f, 10.0f, 0.0f)) < 0.05f);
    CHECK(degreesFromPerpendicular(second.direction) < 0.5f);
}

TEST_CASE("deleting a line: plates across it cross none, those across later lines keep theirs")
{
    auto folder = test::scratchDir("app_state_fracture_delete");
    AppState state(builtinCatalog());
    lineOnPlane(state, folder);
    REQUIRE(state.addFracturePoint({30.0f, -30.0f, 0.0f}).ok()); // a second line, at x = 30
    REQUIRE(state.addFracturePoint({30.0f, 30.0f, 0.0f}).ok());
    REQUIRE(state.endFractureLine().ok());
    REQUIRE(state.placeAcross(0, {0.0f, 0.0f, 0.0f}).ok());
    REQUIRE(state.keep());
    REQUIRE(state.placeAcross(1, {30.0f, 0.0f, 0.0f}).ok());
    state.removeFracture(0);
    CHECK(state.fractures().size() == 1);
    CHECK_FALSE(state.kept()[0].planned.across);
    CHECK(state.current().planned.across == 0); // the line at x = 30, now the first
    const Plan plan = state.toPlan();
    REQUIRE(plan.fractures.size() == 1);
    CHECK(plan.fractures[0].points[0].x == doctest::Approx(30.0f));
}

TEST_CASE("each fracture edit undone gives back the plan JSON before it, redone the JSON after it")
{
    auto folder = test::scratchDir("app_state_fracture_undo");
    struct Edit {
        const char* name;
        EditKind kind;
        std::function<void(AppState&)> change;
    };
    const std::vector<Edit> edits = {
        {"point added", EditKind::FractureLine,
         [](AppState& s) {
             REQUIRE(s.addFracturePoint({-20.0f, -20.0f, 0.0f}).ok());
         }},
        {"point removed", EditKind::FractureLine, [](AppState& s) { REQUIRE(s.removeFracturePoint()); }},
        {"line deleted", EditKind::FractureLine, [](AppState& s) { s.removeFracture(0); }},
        {"placed across", EditKind::Place,
         [](AppState& s) {
             REQUIRE(s.placeAcross(0, {3.0f, 0.0f, 0.0f}).ok());
         }},
        {"parallel plate", EditKind::Parallel, [](AppState& s) { REQUIRE(s.addParallelPlate(12.0f).ok()); }},
    };
    for (const Edit& edit : edits) {
        INFO("edit: " << edit.name);
        AppState state(builtinCatalog());
        lineOnPlane(state, folder);
        REQUIRE(state.placeAcross(0, {-3.0f, -8.0f, 0.0f}).ok());
        REQUIRE(state.addFracturePoint({-20.0f, -30.0f, 0.0f}).ok()); // a second line being drawn
        REQUIRE(state.addFracturePoint({-20.0f, 30.0f, 0.0f}).ok());
        EditHistory history;
        const std::string before = planText(state, folder / "plan.json");
        history.edit(edit.kind, state, EditHistory::Clock::now(), edit.change);
        const std::string after = planText(state, folder / "plan.json");
        REQUIRE(after != before);
        REQUIRE(history.undoSteps() == 1);
        REQUIRE(history.undo(state));
        CHECK(planText(state, folder / "plan.json") == before);
        REQUIRE(history.redo(state));
        CHECK(planText(state, folder / "plan.json") == after);
    }

    // Ending a line leaves the saved plan as it was; undone, the line is drawn on again.
    AppState state(builtinCatalog());
    REQUIRE(state.openBone(test::writePlane(folder)).ok());
    REQUIRE(state.addFracturePoint({0.0f, -30.0f, 0.0f}).ok());
    REQUIRE(state.addFracturePoint({0.0f, 30.0f, 0.0f}).ok());
    EditHistory history;
    const std::string drawn = planText(state, folder / "plan.json");
    history.edit(EditKind::FractureLine, state, EditHistory::Clock::now(),
                 [](AppState& s) { REQUIRE(s.endFractureLine().ok()); });
    CHECK_FALSE(state.drawnLine());
    REQUIRE(history.undoSteps() == 1);
    REQUIRE(history.undo(state));
    CHECK(state.drawnLine() == std::size_t(0));
    CHECK(planText(state, folder / "plan.json") == drawn);
    REQUIRE(state.addFracturePoint({10.0f, 40.0f, 0.0f}).ok()); // the same line goes on
    CHECK(state.fractures().size() == 1);
    CHECK(state.fractures()[0].points.size() == 3);
}

} // namespace platefit
