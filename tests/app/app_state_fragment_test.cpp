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

const RigidMotion kBlobPlaced{rotationAbout({0.0, 0.6, 0.8}, 5.0), glm::dvec3(3.0, 0.0, 0.0)};
const glm::vec3 kSite = kBlobPlaced.apply(glm::vec3(30.0f, 8.0f, 10.0f));

// The blob with a piece cut free about kSite, saved; the piece displaced 4 mm and 8 degrees.
std::filesystem::path writeDisplacedBlob(const std::filesystem::path& folder, TriMesh& home)
{
    home = test::cutFree(test::symmetricBlobMesh(kBlobPlaced), kSite, 16.0f, 2.0f);
    const std::vector<Fragment> pieces = findFragments(home);
    const FragmentPose pose{2, std::uint32_t(pieces.at(1).triangles.size()),
                            motionFromAngles({4.8, 0.0, 6.4}, {0.0, 4.0, 0.0}, pieces.at(1).centre)};
    const auto path = folder / "blob.stl";
    REQUIRE(writeStl(path, *posedMesh(home, pieces, std::span(&pose, 1))));
    return path;
}

// How far the piece's corners are from where they were cut, mm rms (the bone
// read back holds the same triangles in the same order).
double rmsFromHome(const TriMesh& home, const TriMesh& mesh)
{
    REQUIRE(mesh.triangles.size() == home.triangles.size());
    double squares = 0.0;
    const std::vector<std::uint32_t> piece = findFragments(home).at(1).triangles;
    for (const std::uint32_t t : piece) {
        for (int k = 0; k < 3; ++k) {
            squares += std::pow(
                glm::length(mesh.positions[mesh.triangles[t][k]] - home.positions[home.triangles[t][k]]),
                2.0);
        }
    }
    return std::sqrt(squares / double(3 * piece.size()));
}

} // namespace

TEST_CASE("a fragment aligned to the mirror in the viewer: undo, redo, save and open again")
{
    const auto folder = test::scratchDir("app_fragments");
    TriMesh home;
    AppState state(test::builtinCatalog());
    REQUIRE(state.openBone(writeDisplacedBlob(folder, home)));
    const auto homeSurface = Surface::build(std::make_shared<const TriMesh>(home));
    REQUIRE(homeSurface);
    REQUIRE(state.fragments().size() == 2);
    CHECK(rmsFromHome(home, state.bone().mesh()) > 4.0);

    const PlanSnapshot before = state.snapshot();
    const std::string beforeText = test::planText(state, folder / "before.json");
    const auto aligned = state.alignFragmentToMirror(1);
    REQUIRE_MESSAGE(aligned.ok(), aligned.error());
    CHECK(aligned->rmsMm < 0.3);
    CHECK(rmsFromHome(home, state.bone().mesh()) < 0.3);
    REQUIRE(state.fragmentPoses().size() == 1);
    CHECK(state.fragmentPoses()[0].number == 2);

    // A plate on the moved piece sits on it.
    REQUIRE(state.placeAt(kSite));
    test::buildAll(state, true);
    REQUIRE(state.current().implant);
    CHECK(state.bone().surface->closestPoint(state.current().planned.centre)->distance < 0.05f);
    CHECK((*homeSurface)->closestPoint(state.current().planned.centre)->distance < 0.3f);
    const PlanSnapshot after = state.snapshot();
    const std::string afterText = test::planText(state, folder / "after.json");
    CHECK(afterText != beforeText);

    state.restore(before);
    CHECK(test::planText(state, folder / "undone.json") == beforeText);
    CHECK(rmsFromHome(home, state.bone().mesh()) > 4.0);
    state.restore(after);
    CHECK(test::planText(state, folder / "redone.json") == afterText);

    const auto saved = folder / "plan.json";
    REQUIRE(state.savePlan(saved));
    AppState reopened(test::builtinCatalog());
    std::string warning;
    REQUIRE(reopened.openPlan(saved, std::nullopt, &warning));
    CHECK(reopened.fragmentPoses() == state.fragmentPoses());
    CHECK(rmsFromHome(home, reopened.bone().mesh()) < 0.3);
    CHECK(test::planText(reopened, folder / "reopened.json") == afterText);

    // Back where it was scanned.
    REQUIRE(reopened.resetFragment(1));
    CHECK(reopened.fragmentPoses().empty());
    CHECK(rmsFromHome(home, reopened.bone().mesh()) > 4.0);
}

TEST_CASE("moving a fragment that is not there changes nothing")
{
    const auto folder = test::scratchDir("app_fragments_bad");
    TriMesh home;
    AppState state(test::builtinCatalog());
    REQUIRE(state.openBone(writeDisplacedBlob(folder, home)));
    const std::uint64_t edits = state.editCount();
    CHECK(state.moveFragment(2, {}).error().find("no fragment 3") != std::string::npos);
    CHECK_FALSE(state.alignFragmentToMirror(7));
    CHECK(state.editCount() == edits);
}

} // namespace platefit
