// The current plate's fit in the viewer's state: Centre on gap slides it along
// its path onto a slot (one undo step, kept by a saved plan), says why not when
// there is no gap or no plate, and the worker's build carries the fit the panel
// and the kept list show.
#include <doctest/doctest.h>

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

// A 100 mm plane with a slot 3 mm wide along y (|x| < 1.5), and M-4320 along +x clicked at x = 5.
void placeBesideSlot(AppState& state, const std::filesystem::path& folder)
{
    const std::filesystem::path bone = folder / "slot.stl";
    REQUIRE(writeStl(bone, test::slotPlaneMesh(100.0f, 1.5f, 0.5f)).ok());
    REQUIRE(state.openBone(bone).ok());
    state.setArticle("M-4320");
    REQUIRE(state.placeAt({5.0f, 0.0f, 0.0f}).ok());
    state.setAngle(0.0f); // +x: across the slot
}

} // namespace

TEST_CASE("Centre on gap slides the current plate onto a slot: its middle holes either side, and it fits")
{
    auto folder = test::scratchDir("app_state_centre_on_gap");
    AppState state(builtinCatalog());
    CHECK(state.centreOnGap().find("no plate to centre") != std::string::npos);
    placeBesideSlot(state, folder);
    buildAll(state, true);
    const PlateSlot& current = state.current();
    REQUIRE(current.built);
    REQUIRE(current.built->fit);
    // As clicked, the second hole (x = -1) lies over the slot.
    CHECK(current.built->fit->verdict == Verdict::DoesNotFit);
    CHECK_FALSE(current.built->fit->rings[1].onBone);

    EditHistory history;
    std::string why = "not called";
    history.edit(EditKind::CentreOnGap, state, EditHistory::Clock::now(),
                 [&](AppState& s) { why = s.centreOnGap(); });
    CHECK(why.empty());
    // The plate's middle (between its middle holes, 12 mm apart) moves from x = 5 to the slot's middle.
    CHECK(current.planned.shift == doctest::Approx(-5.0f).epsilon(0.02));
    CHECK(current.planned.centre.x == doctest::Approx(5.0f).epsilon(1e-3)); // the click stays where it was
    CHECK(current.builtRevision != current.revision);                       // rebuilt on the worker
    buildAll(state, true);
    REQUIRE(current.built->implant);
    const auto& rings = current.built->implant->rings;
    REQUIRE(rings.size() == 4);
    CHECK(rings[1].centre.x == doctest::Approx(-6.0f).epsilon(0.02));
    CHECK(rings[2].centre.x == doctest::Approx(6.0f).epsilon(0.02));
    CHECK(current.built->fit->verdict == Verdict::Fits);
    REQUIRE(current.built->fit->spans.size() == 1);

    // Centred already: nothing to do, and no edit.
    const std::uint64_t edits = state.editCount();
    CHECK(state.centreOnGap().empty());
    CHECK(state.editCount() == edits);

    // A saved plan keeps the slide; undo takes it back.
    REQUIRE(state.savePlan(folder / "plan.json").ok());
    AppState reopened(builtinCatalog());
    std::string warning;
    REQUIRE(reopened.openPlan(folder / "plan.json", std::nullopt, &warning).ok());
    CHECK(reopened.current().planned.shift == current.planned.shift);
    buildAll(reopened, true);
    REQUIRE(reopened.current().built->implant);
    CHECK(reopened.current().built->implant->rings[1].centre.x == doctest::Approx(rings[1].centre.x));
    REQUIRE(history.undo(state));
    CHECK(state.current().planned.shift == 0.0f);

    // A click puts the plate's centre where it was clicked again.
    REQUIRE(history.redo(state));
    REQUIRE(state.placeAt({20.0f, 0.0f, 0.0f}).ok());
    CHECK(state.current().planned.shift == 0.0f);
}

TEST_CASE("Centre on gap with no gap under the plate says so and changes nothing")
{
    auto folder = test::scratchDir("app_state_no_gap");
    AppState state(builtinCatalog());
    REQUIRE(state.openBone(test::writePlane(folder)).ok());
    REQUIRE(state.placeAt({5.0f, 0.0f, 0.0f}).ok());
    const std::uint64_t edits = state.editCount();
    const std::uint64_t revision = state.current().revision;
    CHECK(state.centreOnGap() == "no gap under the plate");
    CHECK(state.current().planned.shift == 0.0f);
    CHECK(state.editCount() == edits);
    CHECK(state.current().revision == revision);
}

TEST_CASE("a kept plate carries the fit the worker measured, for its verdict in the kept list")
{
    auto folder = test::scratchDir("app_state_kept_fit");
    AppState state(builtinCatalog());
    placeBesideSlot(state, folder);
    REQUIRE(state.keep());
    CHECK_FALSE(state.kept()[0].built); // not built yet: no verdict to show
    buildAll(state, false);
    const PlateSlot& kept = state.kept()[0];
    REQUIRE(kept.built);
    REQUIRE(kept.built->fit);
    CHECK(kept.built->fit->verdict == Verdict::DoesNotFit);
    CHECK(kept.implant.get() == &*kept.built->implant); // the shell drawn is the one measured
}

} // namespace platefit
