// Screws per fragment: on a bone of several fragments a plate's fit counts
// its screws in each fragment they go into, and names one that holds fewer
// than the catalog's minimum. On a plane with a 3 mm slot (two half planes,
// two fragments) and on a whole plane (one fragment: nothing counted).
#include <doctest/doctest.h>

#include <algorithm>
#include <map>
#include <string>

#include "planning/baseline_checks.h"
#include "planning/fragments/fragments.h"
#include "planning/pipeline/plate_report.h"
#include "planning/plate_checks.h"
#include "support/synthetic_surfaces.h"

namespace platefit {

namespace {

constexpr float kSlotHalfWidth = 1.5f;

PlannedPlate plannedAt(const std::string& article, float x)
{
    return {article, {x, 0, 0}, {1, 0, 0}, {}, BaselineMethod::Walk, 1.0f, false};
}

PlateGeometry plateAlongX(const Surface& surface, const std::string& article, float x,
                          const std::vector<std::uint32_t>& fragmentOf)
{
    PlateGeometry geometry = computePlate(surface, test::builtinCatalog(), plannedAt(article, x),
                                          PlateRequest{.buildShell = true, .fragmentOf = fragmentOf});
    REQUIRE_MESSAGE(geometry.problem.empty(), geometry.problem);
    REQUIRE(geometry.fit);
    return geometry;
}

// The fragment under a point of the plane, from the fragments' boxes alone
// (each half plane's box; 0 over the slot).
std::uint32_t fragmentUnder(const std::vector<Fragment>& fragments, const glm::vec3& point)
{
    for (std::size_t i = 0; i < fragments.size(); ++i) {
        if (point.x >= fragments[i].box.min.x && point.x <= fragments[i].box.max.x) {
            return std::uint32_t(i + 1);
        }
    }
    return 0;
}

// The screws each fragment must hold: every hole counted in the fragment under its centre.
std::map<std::uint32_t, int> expectedScrews(const std::vector<Fragment>& fragments, const PlateGeometry& geometry)
{
    std::map<std::uint32_t, int> screws;
    for (const ImplantRing& ring : geometry.implant->rings) {
        const std::uint32_t fragment = fragmentUnder(fragments, ring.centre);
        REQUIRE(fragment != 0);
        ++screws[fragment];
    }
    return screws;
}

void checkScrews(const std::vector<Fragment>& fragments, const PlateGeometry& geometry)
{
    REQUIRE(geometry.fit->fragments);
    const FragmentScrews& counted = *geometry.fit->fragments;
    const auto& rings = geometry.implant->rings;
    REQUIRE(counted.fragment.size() == rings.size());
    for (std::size_t i = 0; i < rings.size(); ++i) {
        CAPTURE(i);
        CHECK(counted.fragment[i] == fragmentUnder(fragments, rings[i].centre));
    }
    const std::map<std::uint32_t, int> expected = expectedScrews(fragments, geometry);
    CHECK(std::map<std::uint32_t, int>(counted.screws.begin(), counted.screws.end()) == expected);
}

} // namespace

TEST_CASE("slot: a plate across the two half planes counts its screws in each, and names one held by one")
{
    const TriMesh mesh = test::slotPlaneMesh(100.0f, kSlotHalfWidth, 0.5f);
    const auto slot = test::surfaceOf(mesh);
    const std::vector<Fragment> fragments = findFragments(mesh);
    REQUIRE(fragments.size() == 2);
    const std::vector<std::uint32_t> fragmentOf = fragmentNumbers(fragments, mesh.triangles.size());
    REQUIRE(fragmentOf.size() == mesh.triangles.size());

    // M-4320 centred on the slot: holes at -12, -6, 6 and 12 mm, two on each half.
    const PlateGeometry across = plateAlongX(*slot, "M-4320", 0.0f, fragmentOf);
    checkScrews(fragments, across);
    REQUIRE(across.fit->fragments->screws.size() == 2);
    CHECK(across.fit->fragments->screws[0].second == 2);
    CHECK(across.fit->fragments->screws[1].second == 2);
    CHECK(across.fit->verdict == Verdict::Fits);

    // The report lists them by fragment.
    const nlohmann::json report = plateReport(plannedAt("M-4320", 0.0f), across);
    CHECK(report["fit"]["screws_per_fragment"] ==
          nlohmann::json::parse(R"([{"fragment": 1, "screws": 2}, {"fragment": 2, "screws": 2}])"));

    // M-4138 at x = 6: holes at -3, 3, 9 and 15 mm, one on the left half, three on the right.
    const PlateGeometry shifted = plateAlongX(*slot, "M-4138", 6.0f, fragmentOf);
    checkScrews(fragments, shifted);
    const std::uint32_t left = fragmentUnder(fragments, {-3, 0, 0});
    CHECK(shifted.fit->verdict == Verdict::Check);
    CHECK(std::find(shifted.fit->reasons.begin(), shifted.fit->reasons.end(),
                    "1 screw in fragment " + std::to_string(left) + ", needs 2") != shifted.fit->reasons.end());

    // All on one half: one fragment holds them all, which is no joint to hold.
    const PlateGeometry oneSide = plateAlongX(*slot, "M-4138", 20.0f, fragmentOf);
    checkScrews(fragments, oneSide);
    CHECK(oneSide.fit->fragments->screws.size() == 1);
    CHECK(oneSide.fit->verdict == Verdict::Fits);
}

TEST_CASE("a bone of one piece has no fragments to count screws in")
{
    const TriMesh mesh = test::planeMesh(100.0f, 1.0f);
    CHECK(fragmentNumbers(findFragments(mesh), mesh.triangles.size()).empty());
    const PlateGeometry alone = plateAlongX(*test::surfaceOf(mesh), "M-4138", 0.0f, {});
    CHECK_FALSE(alone.fit->fragments);
    CHECK_FALSE(plateReport(plannedAt("M-4138", 0.0f), alone)["fit"].contains("screws_per_fragment"));
}

} // namespace platefit
