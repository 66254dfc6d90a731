// The plate's centreline, the bone path closed by a rolling circle of radius r:
// on a plane and a convex circle it is the path itself; over a groove narrower
// than the circle it sags by the circle's sagitta only; in a concave corner it
// is the fillet of radius r; over a convex edge it keeps the edge; across a
// span it runs straight. And the baseline covers the plate along it.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>

#include "planning/baseline_checks.h"
#include "planning/plate/plate_centreline.h"
#include "planning/plate/plate_path.h"
#include "support/synthetic_surfaces.h"

using namespace platefit;
using namespace platefit::test;

namespace {

constexpr float kRadius = 3.0f;

Baseline closedTrace(const Surface& surface, glm::vec3 centre, glm::vec3 direction,
                     float halfLength = kHalfLength, float maxSpan = 0.0f)
{
    BaselineRequest request;
    request.placement = {centre, surface.closestPoint(centre, 1.0f)->normal, direction};
    request.halfLength = halfLength;
    request.maxSpan = maxSpan;
    request.closingRadius = kRadius;
    return computeBaseline(surface, request);
}

void checkOrderedAndUnit(const std::vector<CentrelinePoint>& centreline)
{
    REQUIRE(centreline.size() >= 2);
    for (std::size_t i = 0; i < centreline.size(); ++i) {
        CHECK(glm::length(centreline[i].n) == doctest::Approx(1.0f).epsilon(1e-4));
        CHECK(glm::length(centreline[i].t) == doctest::Approx(1.0f).epsilon(1e-4));
        CHECK(std::abs(glm::dot(centreline[i].n, centreline[i].t)) < 1e-3f);
        if (i > 0) {
            CHECK(centreline[i].sigma > centreline[i - 1].sigma);
            CHECK(centreline[i].s >= centreline[i - 1].s);
            // No step longer than the trace's own spacing.
            CHECK(glm::distance(centreline[i].p, centreline[i - 1].p) < 0.3f);
        }
    }
}

} // namespace

TEST_CASE("on a plane and on a convex circle the centreline is the path itself")
{
    Baseline flat;
    for (float s = -20.0f; s <= 20.0f; s += 1.0f) {
        flat.samples.push_back({{s, 0.0f, 0.0f}, {0, 0, 1}, s});
    }
    const std::vector<CentrelinePoint> onPlane = closePath(flat, kRadius);
    checkOrderedAndUnit(onPlane);
    for (const CentrelinePoint& point : onPlane) {
        CHECK(std::abs(point.p.z) < 1e-6f);
        CHECK(point.sigma == doctest::Approx(point.s).epsilon(1e-5));
        CHECK(point.sigma == doctest::Approx(point.p.x).epsilon(1e-5));
        CHECK(point.onPath);
    }

    const float r = 20.0f;
    Baseline circle;
    for (float s = -20.0f; s <= 20.0f; s += 1.0f) {
        const glm::vec3 p = r * glm::vec3(std::sin(s / r), 0.0f, std::cos(s / r));
        circle.samples.push_back({p, p / r, s});
    }
    const std::vector<CentrelinePoint> onCircle = closePath(circle, kRadius);
    checkOrderedAndUnit(onCircle);
    for (const CentrelinePoint& point : onCircle) {
        // Between samples the chords of the circle are the path: 1 mm chords sag 1/(8 r).
        CHECK(glm::length(point.p) > r - 1.0f / (8.0f * r) - 1e-4f);
        CHECK(glm::length(point.p) < r + 1e-4f);
        CHECK(degreesBetween(point.n, point.p) < 3.0f);
    }
    CHECK(onCircle.back().sigma == doctest::Approx(20.0f).epsilon(1e-3));
}

TEST_CASE("groove 1.5 mm wide and 2 mm deep: the centreline lies across it, sagging by the sagitta")
{
    const float width = 1.5f;
    const auto groove = surfaceOf(grooveMesh(width, 2.0f, 100.0f, 0.5f));
    const Baseline baseline = closedTrace(*groove, {-6.0f, 0.0f, 0.0f}, {1, 0, 0});
    REQUIRE_MESSAGE(baseline.complete(), baseline.problem);
    // The path itself went down the groove and up again.
    const auto deepest = std::min_element(baseline.trace.begin(), baseline.trace.end(),
                                          [](const auto& a, const auto& b) { return a.p.z < b.p.z; });
    CHECK(deepest->p.z == doctest::Approx(-2.0f).epsilon(0.01));
    const std::vector<CentrelinePoint>& centreline = baseline.centreline;
    checkOrderedAndUnit(centreline);
    const float sagitta = kRadius - std::sqrt(kRadius * kRadius - 0.25f * width * width);
    float lowest = 0.0f;
    for (const CentrelinePoint& point : centreline) {
        CHECK(std::abs(point.p.y) < 1e-3f);
        lowest = std::min(lowest, point.p.z);
        if (std::abs(point.p.x) > 0.5f * width + 1e-3f) {
            CHECK(std::abs(point.p.z) < 1e-3f); // on the plane either side
        } else {
            // Over the groove: on the circle resting on both rims, never below it.
            const float onCircle = std::sqrt(kRadius * kRadius - point.p.x * point.p.x) -
                                   std::sqrt(kRadius * kRadius - 0.25f * width * width);
            CHECK(std::abs(point.p.z + onCircle) < 0.01f);
            CHECK((point.onPath == (std::abs(point.p.x) > 0.5f * width - 1e-3f)));
        }
        // The plane's own arc length, plus the arc's over its chord past the
        // groove: the plate is not pulled into the groove.
        const float extra =
            point.p.x > 0.0f ? 2.0f * kRadius * std::asin(0.5f * width / kRadius) - width : 0.0f;
        if (std::abs(point.p.x) > 0.5f * width) {
            CHECK(std::abs(point.sigma - (point.p.x + 6.0f) - extra) < 0.003f);
        }
    }
    CHECK(std::abs(lowest + sagitta) < 0.005f);
    // The baseline was traced on until the centreline covers the half length on
    // both sides, though the path lost 4 mm going down and up the groove.
    CHECK(centreline.front().sigma <= -kHalfLength + 1e-3f);
    CHECK(centreline.back().sigma >= kHalfLength - 1e-3f);
    CHECK(baseline.samples.back().s > kHalfLength + 3.9f);
}

TEST_CASE("concave 90 degree corner: the centreline is the fillet of the circle's radius")
{
    const auto corner = surfaceOf(concaveCornerMesh());
    const Baseline baseline = closedTrace(*corner, {-5.0f, 0.0f, 0.0f}, {1, 0, 0});
    REQUIRE_MESSAGE(baseline.complete(), baseline.problem);
    checkOrderedAndUnit(baseline.centreline);
    float nearest = 1e9f;
    for (const CentrelinePoint& point : baseline.centreline) {
        // The fillet's centre is r from both the floor and the wall.
        const glm::vec2 xz(point.p.x, point.p.z), centre(-kRadius, kRadius);
        if (xz.x > -kRadius && xz.y < kRadius) {
            CHECK(std::abs(glm::distance(xz, centre) - kRadius) < 0.01f);
        } else {
            CHECK((std::abs(xz.y) < 1e-3f || std::abs(xz.x) < 1e-3f));
        }
        CHECK(xz.x <= 1e-3f);
        CHECK(xz.y >= -1e-3f);
        nearest = std::min(nearest, glm::length(xz));
    }
    CHECK(nearest == doctest::Approx(kRadius * (std::sqrt(2.0f) - 1.0f)).epsilon(0.01));
}

TEST_CASE("convex 90 degree edge: the centreline keeps to the edge")
{
    const auto box = surfaceOf(boxEdgeMesh());
    const Baseline baseline = closedTrace(*box, {-5.0f, 0.0f, 0.0f}, {1, 0, 0});
    REQUIRE_MESSAGE(baseline.complete(), baseline.problem);
    checkOrderedAndUnit(baseline.centreline);
    float nearest = 1e9f;
    for (const CentrelinePoint& point : baseline.centreline) {
        nearest = std::min(nearest, glm::length(glm::vec2(point.p.x, point.p.z)));
        CHECK(point.onPath);
        CHECK(point.sigma == doctest::Approx(point.s).epsilon(1e-3));
    }
    CHECK(nearest < 1e-3f);
}

TEST_CASE("across a span the centreline runs straight over the slot")
{
    const auto slot = surfaceOf(slotPlaneMesh(100.0f, 1.5f, 0.5f));
    const Baseline baseline = closedTrace(*slot, {-6.0f, 0.0f, 0.0f}, {1, 0, 0}, kHalfLength, 10.0f);
    REQUIRE_MESSAGE(baseline.complete(), baseline.problem);
    REQUIRE(baseline.spans.size() == 1);
    checkOrderedAndUnit(baseline.centreline);
    for (const CentrelinePoint& point : baseline.centreline) {
        CHECK(std::abs(point.p.z) < 1e-4f);
        CHECK(point.sigma == doctest::Approx(point.p.x + 6.0f).epsilon(1e-3));
    }
    CHECK(sigmaOfS(baseline.centreline, 6.0f) == doctest::Approx(6.0f).epsilon(1e-3));
    CHECK(sOfSigma(baseline.centreline, -3.0f) == doctest::Approx(-3.0f).epsilon(1e-3));
}
