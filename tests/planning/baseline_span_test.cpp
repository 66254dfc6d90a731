// The path across gaps: where the surface ends ahead (a slot in a plane, a
// hole), the path goes on straight and looks for bone again up to the largest
// span; what it crosses is a span {from_s, to_s}. Both methods, both sides.
#include <doctest/doctest.h>

#include <cmath>

#include "planning/baseline_checks.h"
#include "planning/plate/plate_path.h"
#include "support/synthetic_surfaces.h"

using namespace platefit;
using namespace platefit::test;

namespace {

constexpr float kSlotHalfWidth = 1.5f; // the slot is |x| < 1.5

Baseline traceAcross(const Surface& surface, glm::vec3 centre, float maxSpan, BaselineMethod method,
                     float shift = 0.0f)
{
    BaselineRequest request;
    request.placement = {centre, {0, 0, 1}, {1, 0, 0}};
    request.halfLength = kHalfLength;
    request.method = method;
    request.maxSpan = maxSpan;
    request.shift = shift;
    return computeBaseline(surface, request);
}

} // namespace

TEST_CASE("slot: the walk crosses a 3 mm slot as one span and carries on")
{
    const auto slot = surfaceOf(slotPlaneMesh(100.0f, kSlotHalfWidth, 0.5f));
    for (const int side : {1, -1}) {
        CAPTURE(side);
        // 4.5 mm from the slot's near rim, on the side that puts the slot toward side * D.
        const glm::vec3 centre{-6.0f * float(side), 0.0f, 0.0f};
        const Baseline walk = traceAcross(*slot, centre, 10.0f, BaselineMethod::Walk);
        REQUIRE_MESSAGE(walk.complete(), walk.problem);
        checkWellFormed(*slot, walk);
        REQUIRE(walk.spans.size() == 1);
        const Span& span = walk.spans[0];
        // From the near rim (4.5 mm away) to the far rim (7.5 mm away), along the side.
        const float nearRim = 4.5f * float(side), farRim = 7.5f * float(side);
        CHECK(span.fromS == doctest::Approx(std::min(nearRim, farRim)).epsilon(0.02 / 7.5));
        CHECK(span.toS == doctest::Approx(std::max(nearRim, farRim)).epsilon(0.02 / 7.5));
        for (const BaselineSample& sample : walk.samples) {
            // Straight on across the slot: the path stays on the plane's line.
            CHECK(std::abs(sample.p.z) < 1e-4f);
            CHECK(std::abs(sample.p.y) < 1e-4f);
            CHECK(sample.p.x == doctest::Approx(centre.x + sample.s).epsilon(1e-3));
        }
        // The fine trace the samples came from is ordered by s and holds both rims.
        REQUIRE(walk.trace.size() > walk.samples.size());
        for (std::size_t i = 1; i < walk.trace.size(); ++i) {
            CHECK(walk.trace[i].s > walk.trace[i - 1].s);
        }

        const Baseline cascade = traceAcross(*slot, centre, 10.0f, BaselineMethod::Cascade);
        REQUIRE_MESSAGE(cascade.complete(), cascade.problem);
        REQUIRE(cascade.spans.size() == 1);
        // Rays 1 mm apart: the span ends at the last ray on each side of the slot.
        CHECK(cascade.spans[0].fromS <= std::min(nearRim, farRim) + 1e-3f);
        CHECK(cascade.spans[0].fromS >= std::min(nearRim, farRim) - 1.0f - 1e-3f);
        CHECK(cascade.spans[0].toS >= std::max(nearRim, farRim) - 1e-3f);
        CHECK(cascade.spans[0].toS <= std::max(nearRim, farRim) + 1.0f + 1e-3f);
    }
}

TEST_CASE("slot: with no span allowed, or a smaller one, the surface ends at the near rim")
{
    const auto slot = surfaceOf(slotPlaneMesh(100.0f, kSlotHalfWidth, 0.5f));
    for (const float maxSpan : {0.0f, 2.5f}) {
        CAPTURE(maxSpan);
        const Baseline walk = traceAcross(*slot, {-6.0f, 0.0f, 0.0f}, maxSpan, BaselineMethod::Walk);
        CHECK(walk.problem == "surface ends 4.5 mm from the centre toward +D");
        CHECK(walk.spans.empty());
        REQUIRE(walk.end);
        CHECK(walk.end->distance == doctest::Approx(4.5f).epsilon(0.01));
        const Baseline cascade = traceAcross(*slot, {-6.0f, 0.0f, 0.0f}, maxSpan, BaselineMethod::Cascade);
        CHECK(cascade.problem.find("misses") != std::string::npos);
        CHECK(cascade.spans.empty());
    }
}

TEST_CASE("a hole wider than the largest span still ends the path")
{
    // The hole is 16 mm across, the largest span 10 mm.
    const auto holed = surfaceOf(planeWithHoleMesh(100.0f, 8.0f, 1.0f));
    const Baseline walk = traceAcross(*holed, {-11.0f, 0.4f, 0.0f}, 10.0f, BaselineMethod::Walk);
    CHECK(walk.problem == "surface ends 3.0 mm from the centre toward +D");
    const Baseline cascade = traceAcross(*holed, {-11.0f, 0.4f, 0.0f}, 10.0f, BaselineMethod::Cascade);
    CHECK(cascade.problem.find("misses") != std::string::npos);
    CHECK(cascade.problem.find("toward +D") != std::string::npos);
}

TEST_CASE("a thin wall's edge is no gap: nothing lies ahead, so the walk still folds away")
{
    const auto wall = surfaceOf(gridBoxMesh({-30.0f, -30.0f, -0.3f}, {0.0f, 30.0f, 0.0f}, 1.0f));
    const Baseline walk = traceAcross(*wall, {-5.0f, 0.0f, 0.0f}, 10.0f, BaselineMethod::Walk);
    CHECK(walk.problem.find("folds away") != std::string::npos);
    CHECK(walk.spans.empty());
}

TEST_CASE("a shifted baseline covers the stretch around the shifted middle")
{
    const auto plane = surfaceOf(planeMesh(100.0f, 1.0f));
    for (const float shift : {5.0f, -7.5f}) {
        CAPTURE(shift);
        const Baseline walk = traceAcross(*plane, {0.0f, 0.0f, 0.0f}, 10.0f, BaselineMethod::Walk, shift);
        REQUIRE(walk.complete());
        checkWellFormed(*plane, walk, 1.0f, 0.05f, 0.0f);
        CHECK(walk.samples.front().s <= shift - kHalfLength + 1e-3f);
        CHECK(walk.samples.front().s > shift - kHalfLength - 1.0f);
        CHECK(walk.samples.back().s >= shift + kHalfLength - 1e-3f);
        CHECK(walk.samples.back().s < shift + kHalfLength + 1.0f);
    }
}
