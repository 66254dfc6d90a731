// Tests of edited markers: a dragged baseline point slides on the bone, and the
// baseline passes through it, straight on beyond the outermost one.
#include <doctest/doctest.h>

#include <cmath>

#include "planning/baseline_checks.h"
#include "planning/plate/plate_path.h"
#include "support/synthetic_surfaces.h"

using namespace platefit;
using namespace platefit::test;

namespace {

// The distance from p to the nearest sample.
float nearestSample(const Baseline& baseline, const glm::vec3& p)
{
    float nearest = std::numeric_limits<float>::infinity();
    for (const auto& sample : baseline.samples) {
        nearest = std::min(nearest, glm::distance(sample.p, p));
    }
    return nearest;
}

float distanceToLine(const glm::vec3& p, const glm::vec3& origin, const glm::vec3& unitDirection)
{
    const glm::vec3 v = p - origin;
    return glm::length(v - glm::dot(v, unitDirection) * unitDirection);
}

} // namespace

TEST_CASE("plane: the baseline bends through a marker dragged sideways and runs on straight")
{
    const auto plane = surfaceOf(planeMesh());
    const glm::vec3 marker{6.0f, 1.0f, 0.0f}; // the sample at s = 6, dragged 1 mm aside
    BaselineRequest request;
    request.placement = {{0, 0, 0}, {0, 0, 1}, {1, 0, 0}};
    request.halfLength = kHalfLength;
    request.markers = {{6.0f, marker}};
    const Baseline baseline = computeBaseline(*plane, request);
    CHECK(baseline.complete());
    checkWellFormed(*plane, baseline);
    CHECK(nearestSample(baseline, marker) < 1e-4f);
    const float markerArc = glm::length(marker);
    const glm::vec3 toMarker = marker / markerArc;
    for (const auto& sample : baseline.samples) {
        if (sample.s <= 0.0f) {
            CHECK(glm::distance(sample.p, glm::vec3(sample.s, 0, 0)) < 1e-3f); // the other side is untouched
        } else if (sample.s <= markerArc + 1e-4f) {
            CHECK(distanceToLine(sample.p, {0, 0, 0}, toMarker) < 0.01f);
            CHECK(glm::length(sample.p) == doctest::Approx(sample.s).epsilon(1e-3));
        } else {
            CHECK(glm::distance(sample.p, marker + (sample.s - markerArc) * toMarker) < 0.01f);
        }
    }
    CHECK(baseline.samples.back().s >= kHalfLength);
}

TEST_CASE("sphere: markers on both sides lie on the baseline, which stays on the surface")
{
    const auto sphere = surfaceOf(sphereMesh());
    const auto centre = placeOnSurface(*sphere, {0, 0, 52}, {1, 0, 0});
    REQUIRE(centre.ok());
    // Points near the samples at s = 6, 12 and -9, moved aside and snapped to the bone
    // as a drag under the cursor does.
    const auto dragged = [&](float s, float aside) {
        const float angle = s / 50.0f;
        const auto p =
            placeOnSurface(*sphere, {50.0f * std::sin(angle), aside, 50.0f * std::cos(angle)}, {1, 0, 0});
        REQUIRE(p.ok());
        return EditedMarker{s, p->centre};
    };
    BaselineRequest request;
    request.placement = *centre;
    request.halfLength = kHalfLength;
    request.markers = {dragged(12.0f, -1.0f), dragged(-9.0f, 0.5f), dragged(6.0f, 1.5f)};
    const Baseline baseline = computeBaseline(*sphere, request);
    CHECK(baseline.complete());
    // Between markers the spacing is the path's length over a whole number of
    // steps: 6.5 mm between the two markers on +D becomes 6 steps of 1.08 mm.
    checkWellFormed(*sphere, baseline, 1.0f, 0.1f);
    for (const auto& marker : request.markers) {
        CAPTURE(marker.s);
        CHECK(nearestSample(baseline, marker.position) < 1e-3f);
    }
    for (const auto& sample : baseline.samples) {
        CHECK(glm::length(sample.p) == doctest::Approx(50.0f).epsilon(0.01 / 50.0));
        CHECK(degreesBetween(sample.n, sample.p) < 1.0f);
    }
}

TEST_CASE("a marker that cannot be reached is reported")
{
    const auto holed = surfaceOf(planeWithHoleMesh(100.0f, 5.0f, 1.0f));
    BaselineRequest request;
    request.placement = {{-10.0f, 0, 0}, {0, 0, 1}, {1, 0, 0}};
    request.halfLength = kHalfLength;
    request.markers = {{15.0f, {5.0f, 0.0f, 0.0f}}}; // across the hole
    const Baseline across = computeBaseline(*holed, request);
    CHECK_FALSE(across.complete());
    REQUIRE(across.end);
    CHECK(across.end->side == 1);
    CHECK(across.end->distance == doctest::Approx(5.0f).epsilon(0.01));

    request.markers = {{6.0f, {-4.0f, 0.0f, 30.0f}}}; // nowhere near the bone
    const Baseline off = computeBaseline(*holed, request);
    CHECK_FALSE(off.complete());
    CHECK(off.problem.find("off the surface") != std::string::npos);
}
