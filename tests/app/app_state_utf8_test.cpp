// Saving the viewer's plan when the bone's file name is not valid UTF-8
// (issue 11, defect 11): Ctrl+S calls AppState::savePlan, which must answer
// with a message, keep every plate and never throw (it aborted the viewer).
#include <doctest/doctest.h>

#include "app/model/app_state.h"
#include "mesh/mesh_io.h"
#include "support/synthetic_surfaces.h"
#include "support/test_files.h"

namespace platefit {

TEST_CASE("defect 11: saving a plan on a bone whose name is not UTF-8 gives a message, keeps the plates")
{
    const auto folder = test::scratchDir("app_state_utf8");
    // "schädel.stl" with the ä in Latin-1: a valid Linux file name, not UTF-8.
    const std::filesystem::path bone = folder / "sch\xe4"
                                                "del.stl";
    REQUIRE(writeStl(bone, test::planeMesh(100.0f, 1.0f)).ok());
    auto catalog = Catalog::builtin();
    REQUIRE(catalog.ok());
    AppState state(std::make_shared<const Catalog>(std::move(*catalog)));
    REQUIRE(state.openBone(bone).ok());
    REQUIRE(state.placeAt({3.0f, -2.0f, 4.0f}).ok());
    REQUIRE(state.keep());
    const auto plan = folder / "plan.json";
    Status saved = Done{};
    CHECK_NOTHROW(saved = state.savePlan(plan));
    REQUIRE_FALSE(saved.ok());
    CHECK(saved.error().find("not valid UTF-8") != std::string::npos);
    CHECK_FALSE(std::filesystem::exists(plan));
    CHECK(state.placedPlates().size() == 1);
    CHECK(state.hasUnsavedChanges()); // the plate is still there to save under another name
}

} // namespace platefit
