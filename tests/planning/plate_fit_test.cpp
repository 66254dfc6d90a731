// The fit on shapes with known answers: a sphere (a flat ring's rim stands off
// by the sagitta r^2 / 2R), a cylinder (each bridge bends pitch / R), a slab
// (every hole sees its thickness and gets the longest screw that stays inside),
// a 90 degree edge (the bars bend as far as they may and the plate stands off:
// it does not fit, and the verdict says which bars cannot follow). Nothing of the plate is
// inside the bone, measured by ray parity.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>

#include "planning/baseline_checks.h"
#include "planning/pipeline/plate_pipeline.h"
#include "planning/plate_checks.h"
#include "support/synthetic_surfaces.h"

using namespace platefit;
using test::degreesBetween;

namespace {

PlateGeometry place(const Surface& surface, const std::string& article, glm::vec3 centre, glm::vec3 direction)
{
    return test::buildAndCheck(surface, {article, centre, direction, {}, BaselineMethod::Walk, 1.0f, true});
}

// The gap of the ring's underside vertices on its outer rim, from the fit's gap map.
std::vector<float> rimGaps(const PlateGeometry& geometry, std::size_t ring, float radius)
{
    const ImplantRing& r = geometry.implant->rings[ring];
    std::vector<float> gaps;
    for (const GapSample& sample : geometry.fit->gapMap) {
        const glm::vec3 offset = geometry.implant->shell.positions[sample.vertex] - r.centre;
        const float fromAxis = glm::length(offset - glm::dot(offset, r.normal) * r.normal);
        if (std::abs(glm::dot(offset, r.normal)) < 1e-4f && std::abs(fromAxis - radius) < 1e-3f) {
            gaps.push_back(sample.gapMm);
        }
    }
    return gaps;
}

} // namespace

TEST_CASE("sphere: a ring's rim stands off the bone by the sagitta r^2 / 2R, and the plate fits")
{
    for (const float R : {20.0f, 50.0f}) {
        CAPTURE(R);
        const auto sphere = test::surfaceOf(test::sphereMesh(R, 6));
        const glm::vec3 centre = R * glm::normalize(glm::vec3(1.0f, 2.0f, 3.0f));
        const PlateGeometry geometry = place(*sphere, "M-4322", centre, directionFromAngle(centre, 30.0f));
        const float r = 0.5f * test::builtinCatalog().find("M-4322")->ringOuterDiameter;
        for (std::size_t i = 0; i < geometry.implant->rings.size(); ++i) {
            CAPTURE(i);
            const std::vector<float> gaps = rimGaps(geometry, i, r);
            REQUIRE(gaps.size() >= 24);
            for (const float gap : gaps) {
                CHECK(std::abs(gap - r * r / (2.0f * R)) < 0.02f);
            }
            const ImplantRing& ring = geometry.implant->rings[i];
            CHECK(std::abs(glm::length(ring.centre) - R) < 0.01f); // touches at the hole
            CHECK(degreesBetween(ring.screwAxis, -ring.centre) < 0.5f);
            const RingFit& hole = geometry.fit->rings[i];
            CHECK(hole.onBone);
            CHECK(hole.gapMm < 0.01f);
            // A solid ball: along the axis the bone goes on for 2R, more than is measured.
            CHECK(hole.boneThicknessMm == doctest::Approx(std::min(2.0f * R, kBoneThicknessCap)));
            REQUIRE(hole.screwMm);
            CHECK(*hole.screwMm == doctest::Approx(8.0f));
        }
        for (const BridgeFit& bridge : geometry.fit->bridges) {
            CHECK(std::abs(bridge.bendDeg - glm::degrees(6.0f / R)) < 0.5f);
            CHECK(bridge.twistDeg < 0.5f);
            CHECK(bridge.inplaneDeg < 0.5f);
        }
        CHECK(geometry.fit->maxPenetrationMm <= 0.05f);
        CHECK(geometry.fit->maxGapMm < 0.5f);
        CHECK(geometry.fit->areaWithin15 == doctest::Approx(1.0f));
        CHECK(geometry.fit->spans.empty());
        // Bent by 6 / R between rings: 17 degrees at R = 20 is over the 15 degrees that fit.
        const bool bentTooFar = glm::degrees(6.0f / R) > test::builtinCatalog().fit().fitsMaxBendDeg;
        CHECK(geometry.fit->verdict == (bentTooFar ? Verdict::Check : Verdict::Fits));
        CHECK(geometry.fit->reasons.size() == (bentTooFar ? 5u : 0u)); // one per bridge
        if (bentTooFar) {
            CHECK(geometry.fit->reasons.front() == "bridge 1 bends 17°, over 15°");
        }
    }
}

TEST_CASE("cylinder: across it each bridge bends pitch / R, along it none does")
{
    const float R = 30.0f;
    const auto cylinder = test::surfaceOf(test::cylinderMesh({0.0f, 0.0f, 1.0f}, R, 120.0f));
    for (const PlateSpec& plate : test::builtinCatalog().plates()) {
        if (!plate.straight()) {
            continue; // a shaped plate is laid arm by arm (issue 22): its builder's tests
        }
        CAPTURE(plate.id);
        const PlateGeometry across = place(*cylinder, plate.id, {R, 0.0f, 0.0f}, {0.0f, 1.0f, 0.0f});
        REQUIRE(across.fit->bridges.size() == plate.pitches.size());
        for (std::size_t i = 0; i < plate.pitches.size(); ++i) {
            CAPTURE(i);
            const float expected = glm::degrees(plate.pitches[i] / R);
            CHECK(std::abs(across.fit->bridges[i].bendDeg - expected) < 0.5f);
            CHECK(across.fit->bridges[i].twistDeg < 0.5f);
        }
        const PlateGeometry along = place(*cylinder, plate.id, {R, 0.0f, 0.0f}, {0.0f, 0.0f, 1.0f});
        for (const BridgeFit& bridge : along.fit->bridges) {
            CHECK(bridge.bendDeg < 0.5f);
        }
        CHECK(along.fit->verdict == Verdict::Fits);
    }
}

TEST_CASE("cylinder, 45 degrees to its axis: each bridge bends and twists as the helix does")
{
    // Along a helix at angle a to the circumference the normal turns by p cos(a) / R
    // between rings p apart: by p cos^2(a) / R about the plate's lateral axis (its
    // normal curvature) and by p sin(a) cos(a) / R about its axis (geodesic torsion).
    const float R = 30.0f, a = glm::radians(45.0f);
    const auto cylinder = test::surfaceOf(test::cylinderMesh({0.0f, 0.0f, 1.0f}, R, 120.0f));
    const glm::vec3 direction(0.0f, std::cos(a), std::sin(a));
    const PlateGeometry geometry = place(*cylinder, "M-4322", {R, 0.0f, 0.0f}, direction);
    for (const BridgeFit& bridge : geometry.fit->bridges) {
        CHECK(std::abs(bridge.bendDeg - glm::degrees(6.0f * std::cos(a) / R)) < 0.5f);
        CHECK(std::abs(bridge.twistDeg - glm::degrees(6.0f * std::sin(a) * std::cos(a) / R)) < 0.5f);
        CHECK(bridge.inplaneDeg < 0.5f);
    }
}

TEST_CASE("slab: every hole sees the slab's thickness and gets the longest screw that stays inside")
{
    const FitThresholds& thresholds = test::builtinCatalog().fit();
    for (const float t : {4.2f, 6.0f, 8.7f, 30.0f}) {
        CAPTURE(t);
        const auto slab =
            test::surfaceOf(test::gridBoxMesh({-40.0f, -20.0f, -t}, {40.0f, 20.0f, 0.0f}, 0.5f));
        const PlateGeometry geometry = place(*slab, "M-4322", {0.0f, 0.0f, 0.0f}, {1.0f, 0.0f, 0.0f});
        const float bone = std::min(t, kBoneThicknessCap);
        // Lengths from the underside: the tip at least the margin inside both faces.
        std::optional<float> expected;
        for (const float length : test::builtinCatalog().find("M-4322")->system.screwLengths) {
            if (length >= thresholds.screwBoneMargin && length <= bone - thresholds.screwBoneMargin) {
                expected = length;
            }
        }
        for (const RingFit& hole : geometry.fit->rings) {
            CHECK(hole.onBone);
            CHECK(hole.gapMm < 0.01f);
            CHECK(std::abs(hole.boneThicknessMm - bone) < 0.05f);
            CHECK(hole.screwMm.has_value() == expected.has_value());
            if (expected && hole.screwMm) {
                CHECK(*hole.screwMm == doctest::Approx(*expected));
            }
        }
        CHECK(geometry.fit->maxGapMm < 0.01f);
        CHECK(geometry.fit->areaWithin05 == doctest::Approx(1.0f));
        // Too thin a slab for any screw is worth a look, not a plate that fits.
        CHECK(geometry.fit->verdict == (expected ? Verdict::Fits : Verdict::Check));
    }
}

TEST_CASE(
    "90 degree box edge: the bars bend as far as they may, the plate stands off the side and does not fit")
{
    const auto box = test::surfaceOf(test::boxEdgeMesh(0.5f));
    const PlateGeometry geometry = place(*box, "M-4322", {-5.0f, 0.0f, 0.0f}, {1.0f, 0.0f, 0.0f});
    const PlateSpec& plate = *test::builtinCatalog().find("M-4322");
    // A bar L long bent no tighter than the system's radius r turns at most L / r:
    // far less than the edge's 90 degrees, and more than the 15 that fit.
    const float mostBend =
        glm::degrees((plate.pitches[0] - plate.ringOuterDiameter) / plate.system.minBendRadius);
    float largest = 0.0f;
    for (const BridgeFit& bridge : geometry.fit->bridges) {
        largest = std::max(largest, bridge.bendDeg);
    }
    CHECK(largest <= mostBend + 0.5f);
    CHECK(largest > test::builtinCatalog().fit().fitsMaxBendDeg);
    // The rings beyond the edge stand off its side: no screw there finds bone near.
    CHECK_FALSE(geometry.fit->rings.back().onBone);
    CHECK(geometry.fit->verdict == Verdict::DoesNotFit);
    const auto& reasons = geometry.fit->reasons;
    CHECK_MESSAGE(std::any_of(reasons.begin(), reasons.end(),
                              [](const std::string& r) {
                                  return r.find("cannot follow a 90° edge") != std::string::npos;
                              }),
                  reasons.front());
}

TEST_CASE("a marker dragged sideways turns the plate in its plane: that bridge's in-plane angle")
{
    const auto plane = test::surfaceOf(test::planeMesh(100.0f, 1.0f));
    // The marker 6 mm along is dragged 1 mm aside: from the centre the path heads
    // for it, atan(1/6) off its old line, and runs on straight.
    PlannedPlate planned{"M-4322", {0, 0, 0}, {1, 0, 0}, {{6.0f, {6.0f, 1.0f, 0.0f}}}, BaselineMethod::Walk,
                         1.0f,     true};
    const PlateGeometry geometry = test::buildAndCheck(*plane, planned);
    const float turn = glm::degrees(std::atan(1.0f / 6.0f));
    REQUIRE(geometry.fit->bridges.size() == 5);
    for (std::size_t i = 0; i < 5; ++i) {
        CAPTURE(i);
        // The middle bridge (rings at -3 and +3) holds the turn at the centre.
        CHECK(std::abs(geometry.fit->bridges[i].inplaneDeg - (i == 2 ? turn : 0.0f)) < 0.5f);
        CHECK(geometry.fit->bridges[i].bendDeg < 0.1f);
        CHECK(geometry.fit->bridges[i].twistDeg < 0.1f);
    }
}
