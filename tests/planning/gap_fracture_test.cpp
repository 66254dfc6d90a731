// Points in a gap, downstream: on the thick slab with a through-gap (a far
// wall 60 mm behind), a plate whose centre lies in the gap is built across it
// from there, rings on bone on both sides; a fracture line drawn in the gap runs
// along its middle at the front's level, as long as the gap between its points;
// a plate placed across it is centred on the gap, two screws on each side.
#include <doctest/doctest.h>

#include <cmath>

#include "planning/baseline_checks.h"
#include "planning/fracture/fracture_plates.h"
#include "planning/plate_checks.h"
#include "support/synthetic_surfaces.h"

using namespace platefit;

namespace {

constexpr float kHalfGap = 1.5f; // the gap |x| < 1.5 through the slab; its front z = 0
constexpr float kMaxSpan = 10.0f;

PlannedPlate plateAt(const std::string& article, glm::vec3 centre)
{
    return {article, centre, {1, 0, 0}, {}, BaselineMethod::Walk, 1.0f, false};
}

// Every ring on the front (z = 0) beside the gap, not in it.
void checkRingsBesideGap(const Implant& implant)
{
    for (const ImplantRing& ring : implant.rings) {
        CAPTURE(ring.centre);
        CHECK(std::abs(ring.centre.z) < 0.05f);
        CHECK(std::abs(ring.centre.x) > kHalfGap + 1.0f);
    }
}

} // namespace

TEST_CASE("a plate whose centre lies in the slab's gap is built across it from there")
{
    const auto slab = test::surfaceOf(test::gappedSlabMesh(kHalfGap));
    const PlateGeometry geometry = test::buildAndCheck(*slab, plateAt("M-4320", {0.3f, 4.0f, 0.0f}));
    // The centre stays in the gap at the front's level, its normal the front's.
    CHECK(glm::distance(geometry.placement.centre, glm::vec3(0.3f, 4.0f, 0.0f)) < 0.05f);
    CHECK(test::degreesBetween(geometry.placement.normal, {0, 0, 1}) < 1.0f);
    // One span across the gap, from rim to rim, and the path on the front beyond it.
    REQUIRE(geometry.baseline.spans.size() == 1);
    CHECK(geometry.baseline.spans[0].fromS == doctest::Approx(-kHalfGap - 0.3f).epsilon(0.05));
    CHECK(geometry.baseline.spans[0].toS == doctest::Approx(kHalfGap - 0.3f).epsilon(0.05));
    for (const BaselineSample& sample : geometry.baseline.samples) {
        CHECK(std::abs(sample.p.z) < 1e-3f);
    }
    checkRingsBesideGap(*geometry.implant);
    REQUIRE(geometry.fit);
    for (const RingFit& hole : geometry.fit->rings) {
        CHECK(hole.onBone);
    }
}

TEST_CASE("a fracture line drawn in the gap runs along its middle at the front's level; a plate across "
          "it is centred on the gap")
{
    const auto slab = test::surfaceOf(test::gappedSlabMesh(kHalfGap));
    // Typed in the gap: at the front's level, a little above it, a little down in it.
    const std::vector<glm::vec3> typed{{0.2f, -15.0f, 0.0f}, {-0.3f, 0.0f, 1.0f}, {0.1f, 15.0f, -2.0f}};
    const Expected<FractureLine> traced = traceFracture(*slab, typed, kMaxSpan);
    REQUIRE_MESSAGE(traced.ok(), (traced.ok() ? "" : traced.error()));
    const FractureLine& line = *traced;
    CHECK(line.warnings.empty());
    REQUIRE(line.points.size() == 3);
    float chords = 0.0f;
    for (std::size_t i = 0; i < 3; ++i) {
        CHECK(std::abs(line.points[i].z) < 0.05f);
        CHECK(std::abs(line.points[i].x - typed[i].x) < 0.5f);
        CHECK(std::abs(line.points[i].y - typed[i].y) < 0.05f);
        chords += i > 0 ? glm::distance(line.points[i], line.points[i - 1]) : 0.0f;
    }
    for (const BaselineSample& sample : line.path) {
        CHECK(std::abs(sample.p.x) < kHalfGap);
        CHECK(std::abs(sample.p.z) < 0.05f);
        CHECK(test::degreesBetween(sample.n, {0, 0, 1}) < 1.0f);
    }
    // As long as the gap between its points: straight across the air, no detour.
    CHECK(line.length() == doctest::Approx(chords).epsilon(1e-4));
    CHECK(line.length() < 30.1f);

    // Across the line near y = 5: on the line, aimed across the gap, centred on it.
    const std::vector<FractureLine> lines{line};
    Expected<PlannedPlate> planned =
        plateAcross(plateAt("M-4320", {5, 5, 0}), lines[0], 0, glm::vec3(5, 5, 0));
    REQUIRE(planned.ok());
    CHECK(std::abs(planned->centre.x) < kHalfGap);
    CHECK(std::abs(planned->centre.z) < 0.05f);
    CHECK(std::abs(planned->direction.x) > 0.99f);
    const PlateGeometry geometry = test::buildAndCheck(*slab, *planned, true, &lines);
    CHECK(geometry.warning.empty());
    checkRingsBesideGap(*geometry.implant);
    // M-4320's long middle bar spans the gap: its middle over the gap's middle.
    const auto& rings = geometry.implant->rings;
    REQUIRE(rings.size() == 4);
    const float middle = 0.5f * (rings[1].centre.x + rings[2].centre.x);
    CHECK(std::abs(middle) < 0.3f);
    REQUIRE(geometry.fit->fracture);
    CHECK(geometry.fit->fracture->left == 2);
    CHECK(geometry.fit->fracture->right == 2);
}

TEST_CASE("a stretch from bone into the gap is walked from the gap's end; it ends on both points")
{
    const auto slab = test::surfaceOf(test::gappedSlabMesh(kHalfGap));
    for (const bool intoGap : {true, false}) {
        CAPTURE(intoGap);
        const glm::vec3 onBone{6.0f, -10.0f, 0.0f}, inGap{0.0f, 5.0f, 0.0f};
        const std::vector<glm::vec3> typed =
            intoGap ? std::vector<glm::vec3>{onBone, inGap} : std::vector<glm::vec3>{inGap, onBone};
        const Expected<FractureLine> line = traceFracture(*slab, typed, kMaxSpan);
        REQUIRE(line.ok());
        CHECK(line->warnings.empty());
        CHECK(glm::distance(line->path.front().p, typed.front()) < 0.05f);
        CHECK(glm::distance(line->path.back().p, typed.back()) < 0.05f);
        const float chord = glm::distance(onBone, inGap);
        CHECK(line->length() > chord - 1e-3f);
        CHECK(line->length() < chord + 0.5f);
        for (const BaselineSample& sample : line->path) {
            CHECK(std::abs(sample.p.z) < 0.05f);
        }
    }
}
