// The viewer's bone split along a fracture line drawn on it: two fragments
// where there was one, undone and redone, saved and opened again, refused
// while a fragment is moved or when the line cuts nothing, and joined again
// when the line is deleted.
#include <doctest/doctest.h>

#include "app_fixtures.h"
#include "mesh/mesh_io.h"
#include "support/fragment_shapes.h"
#include "support/test_files.h"

namespace platefit {

namespace {

// The bar (x from -20 to 20) opened, with a line drawn across its top at
// x = 0.3 from y = fromY to toY (none when both are 0).
void openBarWithLine(AppState& state, const std::filesystem::path& folder, float fromY = -4.0f, float toY = 4.0f)
{
    const auto path = folder / "bar.stl";
    REQUIRE(writeStl(path, test::splittableBar()));
    REQUIRE(state.openBone(path));
    if (fromY == 0.0f && toY == 0.0f) {
        return;
    }
    REQUIRE(state.addFracturePoint({0.3f, fromY, 6.0f}));
    REQUIRE(state.addFracturePoint({0.3f, toY, 6.0f}));
    REQUIRE(state.endFractureLine());
}

// The index of the piece on the line's +x side.
std::size_t rightPiece(const AppState& state)
{
    return state.fragments()[0].box.min.x > 0.0f ? 0 : 1;
}

} // namespace

TEST_CASE("a bone split along a line in the viewer: undo, redo, save and open again")
{
    const auto folder = test::scratchDir("app_split");
    AppState state(test::builtinCatalog());
    openBarWithLine(state, folder);
    REQUIRE(state.fragments().size() == 1);
    const PlanSnapshot before = state.snapshot();
    const std::string beforeText = test::planText(state, folder / "before.json");

    REQUIRE(state.setSplitsBone(0, true));
    REQUIRE(state.fragments().size() == 2);
    // The two pieces meet at the line: one on each side of x = 0.3.
    const std::size_t right = rightPiece(state);
    CHECK(state.fragments()[1 - right].box.min.x == doctest::Approx(-20.0f));
    CHECK(state.fragments()[1 - right].box.max.x == doctest::Approx(0.3f).epsilon(1e-4));
    CHECK(state.fragments()[right].box.min.x == doctest::Approx(0.3f).epsilon(1e-4));
    const PlanSnapshot after = state.snapshot();
    const std::string afterText = test::planText(state, folder / "after.json");
    CHECK(afterText.find("\"splits_bone\": true") != std::string::npos);

    state.restore(before);
    CHECK(state.fragments().size() == 1);
    CHECK(test::planText(state, folder / "undone.json") == beforeText);
    state.restore(after);
    CHECK(state.fragments().size() == 2);
    CHECK(test::planText(state, folder / "redone.json") == afterText);

    // A fragment of the split bone moved, saved and opened again: split the same way.
    REQUIRE(state.moveFragment(right, {glm::dmat3(1.0), glm::dvec3(3.0, 0.0, 0.0)}));
    const auto saved = folder / "plan.json";
    REQUIRE(state.savePlan(saved));
    AppState reopened(test::builtinCatalog());
    REQUIRE(reopened.openPlan(saved, std::nullopt, nullptr));
    REQUIRE(reopened.fragments().size() == 2);
    CHECK(reopened.fragmentPoses() == state.fragmentPoses());
    // The piece right of the line, x from 0.3 to 20, moved 3 mm along x: from 3.3 to 23.
    std::size_t between = 0, beyond = 0;
    for (const glm::vec3& p : reopened.bone().mesh().positions) {
        between += p.x > 0.31f && p.x < 3.29f ? 1 : 0;
        beyond += p.x > 20.01f ? 1 : 0;
    }
    CHECK(between == 0);
    CHECK(beyond > 0);
    // Its pieces are described where they were scanned, as the poses start from there.
    CHECK(reopened.fragments()[right].box.min.x == doctest::Approx(0.3f).epsilon(1e-4));
    CHECK(reopened.fragments()[right].centre.x ==
          doctest::Approx(state.fragments()[right].centre.x).epsilon(1e-6));
    CHECK(test::planText(reopened, folder / "reopened.json") == test::planText(state, folder / "moved.json"));

    // While a fragment is moved the pieces keep their numbers: no split changes them.
    const std::uint64_t edits = reopened.editCount();
    const Status refused = reopened.setSplitsBone(0, false);
    REQUIRE_FALSE(refused);
    CHECK(refused.error().find("reset the moved fragments first") != std::string::npos);
    CHECK(reopened.editCount() == edits);
    CHECK(reopened.fragments().size() == 2);

    // Deleting the line joins the pieces: the moved one goes back where it was scanned.
    reopened.removeFracture(0);
    CHECK(reopened.fragments().size() == 1);
    CHECK(reopened.fragmentPoses().empty());
    CHECK(reopened.bone().mesh().triangles.size() == test::splittableBar().triangles.size());
}

TEST_CASE("a line of one point does not split the bone, and changes nothing")
{
    AppState state(test::builtinCatalog());
    openBarWithLine(state, test::scratchDir("app_split_bad"), 0.0f, 0.0f);
    REQUIRE(state.addFracturePoint({0.3f, 0.0f, 6.0f}));
    const Status refused = state.setSplitsBone(0, true);
    REQUIRE_FALSE(refused);
    CHECK(refused.error().find("has one point") != std::string::npos);
    CHECK_FALSE(state.fractures()[0].splitsBone);
    CHECK(state.fragments().size() == 1);
    CHECK_FALSE(state.setSplitsBone(3, true));
}

TEST_CASE("a line that stops short of the bone's edges cuts nothing, and is refused so")
{
    AppState state(test::builtinCatalog());
    openBarWithLine(state, test::scratchDir("app_split_short"), -1.0f, 1.0f);
    const auto before = state.bone().surface;
    const Status refused = state.setSplitsBone(0, true);
    REQUIRE_FALSE(refused);
    CHECK(refused.error().find("the line cuts nothing") != std::string::npos);
    CHECK_FALSE(state.fractures()[0].splitsBone);
    CHECK(state.bone().surface == before);
}

TEST_CASE("a plate across the split counts its screws in each piece, as the pieces lie under its holes")
{
    const auto folder = test::scratchDir("app_split_screws");
    AppState state(test::builtinCatalog());
    openBarWithLine(state, folder);
    REQUIRE(state.setSplitsBone(0, true));
    REQUIRE(state.fragments().size() == 2);
    // M-4320 along the bar, its middle on the cut: two holes each side of x = 0.3.
    state.setArticle("M-4320");
    REQUIRE(state.placeAt({0.3f, 0.0f, 6.0f}).ok());
    state.setAngle(angleOfDirection({0.0f, 0.0f, 1.0f}, {1.0f, 0.0f, 0.0f}));
    test::buildAll(state, true);
    REQUIRE(state.current().built);
    REQUIRE(state.current().built->fit);
    const Fit& fit = *state.current().built->fit;
    REQUIRE(fit.fragments);
    const std::size_t right = rightPiece(state);
    const auto& rings = state.current().built->implant->rings;
    REQUIRE(fit.fragments->fragment.size() == rings.size());
    int onRight = 0;
    for (std::size_t i = 0; i < rings.size(); ++i) {
        CAPTURE(i);
        const bool isRight = rings[i].centre.x > 0.3f;
        onRight += isRight ? 1 : 0;
        CHECK(fit.fragments->fragment[i] == (isRight ? right : 1 - right) + 1);
    }
    CHECK(onRight > 0);
    CHECK(onRight < int(rings.size()));
    CHECK(fit.fragments->screws.size() == 2);
}

} // namespace platefit
