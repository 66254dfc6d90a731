// The viewer's plan with the bone's fragments moved: by hand, onto the mirror,
// undone and redone, saved and opened again, with a plate on the moved piece.
#include <doctest/doctest.h>

#include <cmath>

#include "app_fixtures.h"
#include "mesh/mesh_io.h"
#include "support/fragment_shapes.h"
#include "support/test_files.h"

namespace platefit {

namespace {

// The displaced blob saved for the viewer to open.
std::filesystem::path writeBlob(const std::filesystem::path& folder, const test::DisplacedBlob& blob)
{
    const auto path = folder / "blob.stl";
    REQUIRE(writeStl(path, blob.displaced));
    return path;
}

} // namespace

TEST_CASE("a fragment aligned to the mirror in the viewer: undo, redo, save and open again")
{
    const auto folder = test::scratchDir("app_fragments");
    const test::DisplacedBlob blob = test::displacedBlob();
    AppState state(test::builtinCatalog());
    REQUIRE(state.openBone(writeBlob(folder, blob)));
    const auto homeSurface = Surface::build(std::make_shared<const TriMesh>(blob.home));
    REQUIRE(homeSurface);
    REQUIRE(state.fragments().size() == 2);
    CHECK(test::rmsFromHome(blob.home, state.bone().mesh(), blob.piece) > 4.0);

    const PlanSnapshot before = state.snapshot();
    const std::string beforeText = test::planText(state, folder / "before.json");
    const auto aligned = state.alignFragmentToMirror(1);
    REQUIRE_MESSAGE(aligned.ok(), aligned.error());
    CHECK(aligned->rmsMm < 0.3);
    CHECK(test::rmsFromHome(blob.home, state.bone().mesh(), blob.piece) < 0.3);
    REQUIRE(state.fragmentPoses().size() == 1);
    CHECK(state.fragmentPoses()[0].number == 2);

    // A plate on the moved piece sits on it.
    REQUIRE(state.placeAt(blob.site));
    test::buildAll(state, true);
    REQUIRE(state.current().implant);
    CHECK(state.bone().surface->closestPoint(state.current().planned.centre)->distance < 0.05f);
    CHECK((*homeSurface)->closestPoint(state.current().planned.centre)->distance < 0.3f);
    const PlanSnapshot after = state.snapshot();
    const std::string afterText = test::planText(state, folder / "after.json");
    CHECK(afterText != beforeText);

    state.restore(before);
    CHECK(test::planText(state, folder / "undone.json") == beforeText);
    CHECK(test::rmsFromHome(blob.home, state.bone().mesh(), blob.piece) > 4.0);
    state.restore(after);
    CHECK(test::planText(state, folder / "redone.json") == afterText);

    const auto saved = folder / "plan.json";
    REQUIRE(state.savePlan(saved));
    AppState reopened(test::builtinCatalog());
    std::string warning;
    REQUIRE(reopened.openPlan(saved, std::nullopt, &warning));
    CHECK(reopened.fragmentPoses() == state.fragmentPoses());
    CHECK(test::rmsFromHome(blob.home, reopened.bone().mesh(), blob.piece) < 0.3);
    CHECK(test::planText(reopened, folder / "reopened.json") == afterText);

    // Back where it was scanned.
    REQUIRE(reopened.resetFragment(1));
    CHECK(reopened.fragmentPoses().empty());
    CHECK(test::rmsFromHome(blob.home, reopened.bone().mesh(), blob.piece) > 4.0);
}

TEST_CASE("a fragment moved again in the viewer places the bone's pieces anew, building no BVH")
{
    const auto folder = test::scratchDir("app_fragments_again");
    const test::DisplacedBlob blob = test::displacedBlob();
    AppState state(test::builtinCatalog());
    REQUIRE(state.openBone(writeBlob(folder, blob)));
    CHECK(state.bone().surface->pieceCount() == 0); // as loaded: built whole
    // Outward (the piece is on the blob's +x side), turned a little about its centre.
    const RigidMotion step = motionFromAngles({0.0, 0.0, 3.0}, {1.5, 0.0, 0.0}, state.fragments()[1].centre);
    REQUIRE(state.moveFragment(1, step));
    const std::shared_ptr<const Surface> first = state.bone().surface;
    CHECK(first->pieceCount() == 2);
    REQUIRE(state.moveFragment(1, step));
    CHECK(state.bone().surface->sharesPiecesWith(*first));
    // The piece twice the step from where it was scanned, and the surface answers there.
    const RigidMotion twice = then(step, step);
    CHECK(test::rmsFromHome(blob.displaced, state.bone().mesh(), blob.piece, inverse(twice)) < 1e-4);
    const glm::vec3 corner = blob.displaced.positions[blob.displaced.triangles[blob.piece.front()].x];
    CHECK(state.bone().surface->closestPoint(twice.apply(corner))->distance < 1e-4f);
    CHECK(state.bone().surface->closestPoint(corner)->distance > 0.5f);

    REQUIRE(state.resetFragment(1));
    CHECK(state.fragmentPoses().empty());
    CHECK(state.bone().surface->sharesPiecesWith(*first));
    CHECK(test::rmsFromHome(blob.displaced, state.bone().mesh(), blob.piece) == 0.0);
}

TEST_CASE("moving a fragment that is not there changes nothing")
{
    const auto folder = test::scratchDir("app_fragments_bad");
    AppState state(test::builtinCatalog());
    REQUIRE(state.openBone(writeBlob(folder, test::displacedBlob())));
    const std::uint64_t edits = state.editCount();
    CHECK(state.moveFragment(2, {}).error().find("no fragment 3") != std::string::npos);
    CHECK_FALSE(state.alignFragmentToMirror(7));
    CHECK(state.editCount() == edits);
}

} // namespace platefit
