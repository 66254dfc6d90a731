// Pilot holes on a flat top 20 mm square at z = 0, closed into a solid on a
// base square to +z: a hole along -z runs through to the base; one turned
// 70 degrees from it, or one 45 degrees whose axis would leave through the
// side, is blind, as deep as the solid has room for (worked out here from
// the square's geometry); one with no room for 1.5 mm is refused, named.
// Every solid is one closed shell that does not cross itself, and every
// hole's wall is measured from the mesh (template_checks.h).
#include <doctest/doctest.h>

#include <cmath>

#include "planning/baseline_checks.h"
#include "planning/template/template_solid.h"
#include "planning/template_checks.h"

using namespace platefit;

namespace {

constexpr float kHalf = 10.0f; // the square's half width, mm

// The square's top as a patch: a grid of 1 mm, facing +z.
SurfacePatch flatTop()
{
    SurfacePatch top;
    constexpr int n = 20;
    for (int j = 0; j <= n; ++j) {
        for (int i = 0; i <= n; ++i) {
            top.mesh.positions.push_back({-kHalf + float(i), -kHalf + float(j), 0.0f});
            top.mesh.normals.push_back({0.0f, 0.0f, 1.0f});
            top.values.push_back(0.0f);
        }
    }
    auto at = [](int i, int j) { return std::uint32_t(j * (n + 1) + i); };
    for (int j = 0; j < n; ++j) {
        for (int i = 0; i < n; ++i) {
            top.mesh.triangles.push_back({at(i, j), at(i + 1, j), at(i + 1, j + 1)});
            top.mesh.triangles.push_back({at(i, j), at(i + 1, j + 1), at(i, j + 1)});
        }
    }
    return top;
}

// A hole whose axis passes 0.3 mm above the top at (x, 0), turned by degrees
// from -z toward +x.
PilotHole holeAt(float x, float degrees, std::size_t number)
{
    const float turn = glm::radians(degrees);
    return {{x, 0.0f, 0.3f}, {std::sin(turn), 0.0f, -std::cos(turn)}, 1, number};
}

// The top cut by the holes and closed on a base baseMm below it.
Expected<TemplateSolid> solidWith(const std::vector<PilotHole>& holes, float baseMm)
{
    SurfacePatch top = flatTop();
    cutPilotHoles(top, holes);
    return closeIntoSolid(top.mesh, {0.0f, 0.0f, 1.0f}, baseMm, holes);
}

const PilotHoleWall& wallOf(const TemplateSolid& solid, std::size_t number)
{
    for (const PilotHoleWall& wall : solid.pilotHoles) {
        if (wall.hole.hole == number) {
            return wall;
        }
    }
    FAIL("no wall for hole " << number);
    return solid.pilotHoles.front();
}

} // namespace

TEST_CASE("a pilot hole along -z runs through; one turned 70 degrees is blind, 2 mm deep")
{
    const std::vector<PilotHole> holes{holeAt(-4.0f, 0.0f, 1), holeAt(2.0f, 70.0f, 2)};
    const auto solid = solidWith(holes, 3.0f);
    REQUIRE_MESSAGE(solid.ok(), solid.error());
    test::checkPrintable(solid->mesh);
    test::checkEdgesPaired(solid->mesh);
    REQUIRE(solid->pilotHoles.size() == 2);
    // The top's corners within 0.02 mm of a rim are moved off it, across the
    // axis: by the steep hole's, up to 0.02 sin 70 mm down.
    CHECK(std::abs(solid->baseLevel + 3.0f) < 0.02f);

    const PilotHoleWall& through = wallOf(*solid, 1);
    CHECK(through.blind == BlindReason::None);
    CHECK(through.blindDepthMm == 0.0f);
    test::checkPilotHoleWall(*solid, through, {holes[0].point, holes[0].axis});
    CHECK(through.described() == "plate 1's hole 1: through");

    // Turned 70 degrees (c = cos 70, s = sin 70): the rim's deepest corner is
    // (0.3 + 0.75 s) / c = 2.94 mm down the axis, and the bottom's lowest
    // corner at depth d is 0.3 - (2.94 + d) c - 0.75 s below the top. It stays
    // 0.8 mm above the base (at -3) for d up to 2.3: 2 mm in half-mm steps.
    const PilotHoleWall& steep = wallOf(*solid, 2);
    CHECK(steep.blind == BlindReason::Steep);
    CHECK(steep.degreesFromUp == doctest::Approx(70.0f).epsilon(1e-4));
    CHECK(steep.blindDepthMm == doctest::Approx(2.0f));
    test::checkPilotHoleWall(*solid, steep, {holes[1].point, holes[1].axis});
    CHECK(steep.described() ==
          "plate 1's hole 2: blind, 2.0 mm deep: its axis is 70 degrees from the base's normal, more than 60 "
          "degrees");
}

TEST_CASE("a pilot hole whose axis would leave through the side is blind, as deep as keeps it inside")
{
    // Turned 45 degrees toward the side at x = 10, from x = 5.5, on a base 5 mm
    // below the top: the rim's deepest corner is (0.3 + 0.53) / 0.707 = 1.17
    // mm down the axis, its farthest at x = 6.86. Through, that corner would
    // reach the base's level at x = 11.86, past the side. Blind at depth d,
    // the bottom (b = d + 1.17 down the axis) has its farthest corner at
    // x = 5.5 + 0.707 b + 0.53, 0.8 mm inside the side for d up to 3.3, and its
    // lowest 0.8 mm above the base for d up to 4.4: 3 mm in half-mm steps.
    const std::vector<PilotHole> holes{holeAt(5.5f, 45.0f, 1)};
    const auto solid = solidWith(holes, 5.0f);
    REQUIRE_MESSAGE(solid.ok(), solid.error());
    test::checkPrintable(solid->mesh);
    test::checkEdgesPaired(solid->mesh);
    REQUIRE(solid->pilotHoles.size() == 1);
    const PilotHoleWall& wall = solid->pilotHoles[0];
    CHECK(wall.blind == BlindReason::LeavesSide);
    CHECK(wall.blindDepthMm == doctest::Approx(3.0f));
    test::checkPilotHoleWall(*solid, wall, {holes[0].point, holes[0].axis});
    CHECK(wall.described() == "plate 1's hole 1: blind, 3.0 mm deep: its axis leaves through the template's "
                              "side before the base (45 degrees from the base's normal)");
}

TEST_CASE("a pilot hole with no room along its axis for a blind hole 1.5 mm deep is refused, named")
{
    // From x = 8.5 at 45 degrees, 1.5 mm deep (b = 2.67 down the axis), the
    // bottom's farthest corner is at x = 8.5 + 1.89 + 0.53 = 10.9: past the side.
    const auto solid = solidWith({holeAt(8.5f, 45.0f, 3)}, 3.0f);
    REQUIRE_FALSE(solid.ok());
    CHECK(solid.error().find("the pilot hole of plate 1's hole 3 has no room along its axis even for a blind "
                             "hole 1.5 mm deep") == 0);
}
