// A piece of the real skull's zygoma cut free, displaced and aligned back onto
// the mirror image of the other side (skipped when the skull is absent).
#include <doctest/doctest.h>

#include <cmath>
#include <optional>

#include "planning/fragments/fragment_poses.h"
#include "planning/fragments/mirror_alignment.h"
#include "planning/fragments/mirror_plane.h"
#include "support/fragment_shapes.h"

namespace platefit {

TEST_CASE("a piece of the skull's zygoma cut free and displaced comes back within 2 mm rms")
{
    const std::optional<test::CheekCut> skull = test::skullCheekCut();
    if (!skull) {
        MESSAGE("skipped: skull_yahoo.stl is absent");
        return;
    }
    const TriMesh& cut = skull->cut;
    const auto cutSurface = Surface::build(std::make_shared<const TriMesh>(cut));
    REQUIRE(cutSurface);
    const std::vector<Fragment> fragments = findFragments(cut);
    REQUIRE(fragments.size() >= 2);
    const auto onPiece = (*cutSurface)->closestPoint(skull->cheek, 1.0f);
    REQUIRE(onPiece);
    const int selected = fragmentOfTriangle(fragments, onPiece->triangle);
    REQUIRE(selected > 0);
    const Fragment& piece = fragments[std::size_t(selected)];
    CHECK(piece.triangles.size() > 300);

    const RigidMotion displaced = motionFromAngles({0.0, 8.0, 0.0}, {0.0, -4.0, 0.0}, piece.centre);
    const FragmentPose pose{std::uint32_t(selected + 1), std::uint32_t(piece.triangles.size()), displaced};
    const auto moved = posedMesh(cut, fragments, std::span(&pose, 1));
    REQUIRE(moved);
    const auto plane = findMirrorPlane(**cutSurface);
    REQUIRE(plane);
    const auto aligned = alignToMirror(*moved, fragments, std::size_t(selected), plane->plane);
    REQUIRE_MESSAGE(aligned.ok(), aligned.error());

    const double rms = test::rmsFromHome(cut, *moved, piece.triangles, aligned->motion);
    CHECK(test::rmsFromHome(cut, *moved, piece.triangles) > 4.0);
    CHECK(rms < 2.0);
    MESSAGE("zygoma piece of " << piece.triangles.size() << " triangles: " << rms
                               << " mm rms from its place after alignment (registration rms "
                               << aligned->rmsMm << " mm, the skull's mirror image " << plane->rmsMm
                               << " mm rms from it), " << aligned->iterations << " rounds");
}

} // namespace platefit
