// Plates across gaps and grooves: over a 3 mm slot the plate spans it and,
// centred on the gap, has one middle hole on each side; over a groove narrower
// than a ring it lies across, rings a pitch apart, nothing in the bone.
#include <doctest/doctest.h>

#include <cmath>

#include "planning/baseline_checks.h"
#include "planning/pipeline/plate_pipeline.h"
#include "planning/plate_checks.h"
#include "support/synthetic_surfaces.h"

using namespace platefit;

namespace {

PlateGeometry place(const Surface& surface, const std::string& article, glm::vec3 centre,
                    BaselineMethod method, bool centreOnGap)
{
    return test::buildAndCheck(surface, {article, centre, {1, 0, 0}, {}, method, 1.0f, true}, centreOnGap);
}

// Consecutive rings one pitch apart, their centres on the plane z = 0.
void checkRingsOnPlane(const PlateSpec& plate, const Implant& implant)
{
    for (std::size_t i = 0; i < implant.rings.size(); ++i) {
        CHECK(std::abs(implant.rings[i].centre.z) < 0.01f);
        if (i > 0) {
            const float apart = glm::distance(implant.rings[i].centre, implant.rings[i - 1].centre);
            CHECK(std::abs(apart - plate.pitches[i - 1]) < 0.4f);
        }
    }
}

} // namespace

TEST_CASE("slot: every plate spans a 3 mm slot, and centred on it has a middle hole on each side")
{
    const auto slot = test::surfaceOf(test::slotPlaneMesh(100.0f, 1.5f, 0.5f));
    for (const BaselineMethod method : {BaselineMethod::Walk, BaselineMethod::Cascade}) {
        for (const PlateSpec& plate : test::builtinCatalog().plates()) {
            if (!plate.straight()) {
                continue; // a shaped plate is laid arm by arm (issue 22): its builder's tests
            }
            CAPTURE(std::string(methodName(method)));
            CAPTURE(plate.id);
            // Placed 5 mm beside the slot's middle, the plate crosses it off centre.
            const PlateGeometry asPlaced = place(*slot, plate.id, {5.0f, 0.0f, 0.0f}, method, false);
            REQUIRE(asPlaced.fit->spans.size() == 1);
            CHECK(asPlaced.shift == 0.0f);

            const PlateGeometry centred = place(*slot, plate.id, {5.0f, 0.0f, 0.0f}, method, true);
            CHECK(centred.warning.empty());
            REQUIRE(centred.fit->spans.size() == 1);
            // The plate slid 5 mm toward -D (the cascade's span ends at its rays, 1 mm apart).
            CHECK(std::abs(centred.shift + 5.0f) < (method == BaselineMethod::Walk ? 0.05f : 0.5f));
            const std::vector<float> offsets = plate.holeOffsets();
            int left = 0, right = 0;
            for (std::size_t i = 0; i < offsets.size(); ++i) {
                const float x = centred.implant->rings[i].centre.x;
                CHECK(std::abs(x - (5.0f + centred.shift + offsets[i])) < 0.1f);
                // No hole over the slot: each hole's rim clear of it, on bone.
                CHECK(std::abs(x) - 0.5f * plate.holeDiameter > 1.5f);
                CHECK(centred.fit->rings[i].onBone);
                left += x < 0.0f;
                right += x > 0.0f;
            }
            CHECK(left == right); // the middle of the plate over the middle of the slot
            checkRingsOnPlane(plate, *centred.implant);
            CHECK(centred.fit->verdict == Verdict::Fits);
        }
    }
}

TEST_CASE("a hole over the slot has no bone under it, and the plate does not fit")
{
    const auto slot = test::surfaceOf(test::slotPlaneMesh(100.0f, 1.5f, 0.5f));
    // Centred 3 mm beside the slot, the M-4322's third hole (at -3 mm) is over its middle.
    const PlateGeometry geometry = place(*slot, "M-4322", {3.0f, 0.0f, 0.0f}, BaselineMethod::Walk, false);
    for (std::size_t i = 0; i < geometry.fit->rings.size(); ++i) {
        CAPTURE(i);
        const float x = geometry.implant->rings[i].centre.x;
        CHECK(geometry.fit->rings[i].onBone == (std::abs(x) > 1.5f));
        CHECK(geometry.fit->rings[i].screwMm.has_value() == (std::abs(x) > 1.5f));
    }
    CHECK(std::abs(geometry.implant->rings[2].centre.x) < 0.05f);
    // The ring still rests on the slot's rims either side.
    CHECK(std::abs(geometry.implant->rings[2].centre.z) < 0.01f);
    CHECK(geometry.fit->verdict == Verdict::DoesNotFit);
    CHECK(geometry.fit->reasons.front() == "hole 3 has no bone under it");
}

TEST_CASE("a plate clicked in the middle of a slot has no gap measured at the slot's rim")
{
    const auto slot = test::surfaceOf(test::slotPlaneMesh(100.0f, 1.5f, 0.5f));
    // The centre lies in the slot, at the plane's level (a point in a gap stays
    // in it); the path crosses the slot from it to the rims on both sides, one
    // span, and M-4320's middle bar has a section at each rim: a ray along the
    // rim's very edge finds no bone, but the rim is where the span ends, not a
    // 5 mm gap.
    const PlateGeometry geometry = place(*slot, "M-4320", {0.0f, 0.0f, 0.0f}, BaselineMethod::Walk, false);
    REQUIRE(geometry.fit->spans.size() == 1);
    CHECK(glm::length(geometry.placement.centre) < 1e-3f);
    REQUIRE(geometry.baseline.spans.size() == 1);
    CHECK(geometry.baseline.spans[0].fromS == doctest::Approx(-1.5f).epsilon(0.1));
    CHECK(geometry.baseline.spans[0].toS == doctest::Approx(1.5f).epsilon(0.1));
    CHECK(geometry.fit->maxGapMm < 0.05f);
    CHECK(geometry.fit->verdict == Verdict::Fits);
}

TEST_CASE("centring on a gap with no gap under the plate warns and places it as given")
{
    const auto plane = test::surfaceOf(test::planeMesh(100.0f, 1.0f));
    const PlateGeometry geometry = place(*plane, "M-4320", {5.0f, 0.0f, 0.0f}, BaselineMethod::Walk, true);
    CHECK(geometry.warning == "no gap under the plate");
    CHECK(geometry.shift == 0.0f);
    CHECK(std::abs(geometry.implant->rings[0].centre.x - (5.0f - 12.0f)) < 1e-3f);
}

TEST_CASE("groove 1.5 mm wide and 2 mm deep: the plate lies across it, rings a pitch apart")
{
    const auto groove = test::surfaceOf(test::grooveMesh(1.5f, 2.0f, 100.0f, 0.5f));
    // M-4322 with a ring over the groove; M-4320 with its long bridge over it.
    for (const auto& [article, centreX] : {std::pair{"M-4322", -3.0f}, std::pair{"M-4320", -2.0f}}) {
        CAPTURE(article);
        const PlateSpec& plate = *test::builtinCatalog().find(article);
        const PlateGeometry geometry =
            place(*groove, article, {centreX, 0.0f, 0.0f}, BaselineMethod::Walk, false);
        CHECK(geometry.baseline.spans.empty()); // a groove is bone, not a gap
        checkRingsOnPlane(plate, *geometry.implant);
        // Flat on the plane, not bent into the groove.
        for (const BridgeFit& bridge : geometry.fit->bridges) {
            CHECK(bridge.bendDeg < 1.0f);
        }
    }
}
