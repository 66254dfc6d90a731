// Fracture lines as lines: traced on the bone through their points (on a
// plane, around and along a cylinder, a helix), the nearest point with the
// line's tangent there, which side a point is on, and reach.
#include <doctest/doctest.h>

#include <cmath>

#include "planning/baseline_checks.h"
#include "planning/plate/fracture.h"
#include "support/synthetic_surfaces.h"

using namespace platefit;

namespace {

constexpr float kRadius = 30.0f; // of the test cylinder, about Z
constexpr float kNoSpan = 0.0f;

FractureLine traced(const Surface& surface, const std::vector<glm::vec3>& points, float maxSpan = 10.0f)
{
    Expected<FractureLine> line = traceFracture(surface, points, maxSpan);
    REQUIRE_MESSAGE(line.ok(), (line.ok() ? "" : line.error()));
    CHECK(line->warnings.empty());
    return std::move(*line);
}

// A point on the cylinder at angle phi (radians) and height z.
glm::vec3 onCylinder(float phi, float z) { return {kRadius * std::cos(phi), kRadius * std::sin(phi), z}; }

// Every traced point on the mesh, its s increasing by the distance between points.
void checkOnSurface(const Surface& surface, const FractureLine& line)
{
    for (std::size_t i = 0; i < line.path.size(); ++i) {
        const auto onMesh = surface.closestPoint(line.path[i].p, 1.0f);
        REQUIRE(onMesh);
        CHECK(onMesh->distance < 0.01f);
        if (i > 0) {
            CHECK(line.path[i].s - line.path[i - 1].s ==
                  doctest::Approx(glm::distance(line.path[i].p, line.path[i - 1].p)).epsilon(1e-4));
        }
    }
}

} // namespace

TEST_CASE("a line on a plane: its points snap to the bone, the stretches are straight, its corner is a point")
{
    const auto plane = test::surfaceOf(test::planeMesh(100.0f, 1.0f));
    // Given 2 mm above the plane; the last point twice (a double click ends the line).
    const FractureLine line = traced(*plane, {{-20, 0, 2}, {0, 0, 2}, {0, 15, 2}, {0, 15, 2}});
    REQUIRE(line.points.size() == 3);
    CHECK(glm::distance(line.points[0], glm::vec3(-20, 0, 0)) < 1e-4f);
    CHECK(glm::distance(line.points[2], glm::vec3(0, 15, 0)) < 1e-4f);
    CHECK(line.length() == doctest::Approx(35.0f).epsilon(1e-4));
    REQUIRE(line.pointS.size() == 3);
    CHECK(line.pointS[1] == doctest::Approx(20.0f).epsilon(1e-4));
    checkOnSurface(*plane, line);
    for (const BaselineSample& sample : line.path) {
        // On one of the two stretches.
        CHECK(std::min(std::abs(sample.p.y), std::abs(sample.p.x)) < 1e-4f);
    }
    // Mid-stretch the tangent is the stretch's; at the corner it halves the turn.
    CHECK(test::degreesBetween(lineAt(line, 10.0f).t, {1, 0, 0}) < 0.01f);
    CHECK(test::degreesBetween(lineAt(line, 30.0f).t, {0, 1, 0}) < 0.01f);
    CHECK(test::degreesBetween(lineAt(line, 20.0f).t, {1, 1, 0}) < 0.01f);
    // Past either end, the end.
    CHECK(glm::distance(lineAt(line, -5.0f).p, glm::vec3(-20, 0, 0)) < 1e-4f);
    CHECK(glm::distance(lineAt(line, 99.0f).p, glm::vec3(0, 15, 0)) < 1e-4f);
}

TEST_CASE("a point off the bone is named; one point is a line with no direction")
{
    const auto plane = test::surfaceOf(test::planeMesh(100.0f, 1.0f));
    const Expected<FractureLine> off = traceFracture(*plane, {{0, 0, 0}, {0, 0, 40}}, 10.0f);
    REQUIRE_FALSE(off.ok());
    CHECK(off.error().find("fracture point 2 (0.0, 0.0, 40.0)") != std::string::npos);

    const FractureLine single = traced(*plane, {{3, 4, 1}});
    CHECK_FALSE(single.hasDirection());
    CHECK_FALSE(nearestOnLine(single, {0, 0, 0}));
    CHECK(withinReach(single, {3, 4 + 9.9f, 0}));
    CHECK_FALSE(withinReach(single, {3, 4 + 10.1f, 0}));
    CHECK(traced(*plane, {}).path.empty());
}

TEST_CASE("around a cylinder the line follows the circle; along it, the straight side")
{
    const auto cylinder = test::surfaceOf(test::cylinderMesh({0, 0, 1}, kRadius, 120.0f));
    // Points 20 degrees apart: their chords would cut 0.46 mm into the cylinder.
    std::vector<glm::vec3> around;
    for (int degrees = -40; degrees <= 40; degrees += 20) {
        around.push_back(onCylinder(glm::radians(float(degrees)), 5.0f));
    }
    const FractureLine circle = traced(*cylinder, around);
    checkOnSurface(*cylinder, circle);
    CHECK(circle.length() == doctest::Approx(kRadius * glm::radians(80.0f)).epsilon(0.002));
    for (const float phi : {-0.6f, -0.1f, 0.0f, 0.33f}) {
        CAPTURE(phi);
        // From outside the cylinder, 4 mm off it.
        const glm::vec3 outside = onCylinder(phi, 5.0f) + 4.0f * onCylinder(phi, 0.0f) / kRadius;
        const auto nearest = nearestOnLine(circle, outside);
        REQUIRE(nearest);
        CHECK(glm::distance(nearest->p, onCylinder(phi, 5.0f)) < 0.05f);
        CHECK(nearest->s == doctest::Approx(kRadius * (phi + glm::radians(40.0f))).epsilon(0.003));
        CHECK(test::degreesBetween(nearest->t, {-std::sin(phi), std::cos(phi), 0}) < 0.5f);
        CHECK(test::degreesBetween(nearest->n, onCylinder(phi, 0.0f)) < 1.0f);
    }

    const FractureLine along = traced(*cylinder, {onCylinder(0.3f, -20.0f), onCylinder(0.3f, 20.0f)});
    checkOnSurface(*cylinder, along);
    CHECK(along.length() == doctest::Approx(40.0f).epsilon(1e-3));
    const auto nearest = nearestOnLine(along, onCylinder(0.3f, 7.0f));
    REQUIRE(nearest);
    CHECK(nearest->s == doctest::Approx(27.0f).epsilon(1e-3));
    CHECK(test::degreesBetween(nearest->t, {0, 0, 1}) < 0.5f);
}

TEST_CASE("on a helix the line stays on the helix between its points")
{
    // The helix z = r phi climbs at 45 degrees; it is the cylinder's geodesic, so
    // the walk from one of its points to the next follows it.
    const auto cylinder = test::surfaceOf(test::cylinderMesh({0, 0, 1}, kRadius, 120.0f));
    std::vector<glm::vec3> points;
    for (int k = -3; k <= 3; ++k) {
        points.push_back(onCylinder(0.2f * float(k), kRadius * 0.2f * float(k)));
    }
    const FractureLine helix = traced(*cylinder, points);
    checkOnSurface(*cylinder, helix);
    for (const BaselineSample& sample : helix.path) {
        CHECK(std::abs(sample.p.z - kRadius * std::atan2(sample.p.y, sample.p.x)) < 0.05f);
    }
    CHECK(helix.length() == doctest::Approx(std::sqrt(2.0f) * kRadius * 1.2f).epsilon(0.003));
}

TEST_CASE("left of the line is N x T: the side and the distance in the bone's tangent plane")
{
    const auto plane = test::surfaceOf(test::planeMesh(100.0f, 1.0f));
    // Along +Y with the normal +Z up: left is -X.
    const FractureLine line = traced(*plane, {{0, -20, 0}, {0, 20, 0}});
    const auto at = nearestOnLine(line, {-3, 5, 0});
    REQUIRE(at);
    CHECK(glm::distance(acrossDirection(*at), glm::vec3(-1, 0, 0)) < 1e-4f);
    const LineOffset left = offsetFromLine(*at, {-3, 5, 0.7f});
    CHECK(left.side == 1);
    CHECK(left.distance == doctest::Approx(3.0f)); // the 0.7 mm above the bone left out
    const LineOffset right = offsetFromLine(*nearestOnLine(line, {2, -7, 0}), {2, -7, 0});
    CHECK(right.side == -1);
    CHECK(right.distance == doctest::Approx(2.0f));
    // The same line drawn the other way has its sides the other way round.
    const FractureLine reversed = traced(*plane, {{0, 20, 0}, {0, -20, 0}});
    CHECK(offsetFromLine(*nearestOnLine(reversed, {-3, 5, 0}), {-3, 5, 0}).side == -1);
}

TEST_CASE("nearest point and reach: 10 mm from the line, its ends included; the nearest line wins")
{
    const auto plane = test::surfaceOf(test::planeMesh(100.0f, 1.0f));
    const FractureLine line = traced(*plane, {{-20, 0, 0}, {20, 0, 0}});
    const auto nearest = nearestOnLine(line, {5, 3, 0});
    REQUIRE(nearest);
    CHECK(glm::distance(nearest->p, glm::vec3(5, 0, 0)) < 1e-4f);
    CHECK(nearest->s == doctest::Approx(25.0f));
    CHECK(glm::distance(nearestOnLine(line, {30, 2, 0})->p, glm::vec3(20, 0, 0)) < 1e-4f);

    CHECK(withinReach(line, {5, 9.9f, 0}));
    CHECK_FALSE(withinReach(line, {5, 10.1f, 0}));
    CHECK(withinReach(line, {27, 7, 0}));          // 9.9 mm from its end
    CHECK_FALSE(withinReach(line, {27, 7.2f, 0})); // 10.04 mm
    CHECK(withinReach(line, {5, 4, 0}, 5.0f));
    CHECK_FALSE(withinReach(line, {5, 6, 0}, 5.0f));

    const FractureLine other = traced(*plane, {{-20, 12, 0}, {20, 12, 0}});
    const std::vector<FractureLine> lines{line, other};
    CHECK(lineWithinReach(lines, {0, 5, 0}) == std::optional<std::size_t>(0));
    CHECK(lineWithinReach(lines, {0, 7, 0}) == std::optional<std::size_t>(1));
    CHECK(lineWithinReach(lines, {0, 21, 0}) == std::optional<std::size_t>(1));
    CHECK_FALSE(lineWithinReach(lines, {0, 22.5f, 0}));
    CHECK_FALSE(lineWithinReach(lines, {0, -10.5f, 0}));
    CHECK_FALSE(lineWithinReach({}, {0, 0, 0}));
}

TEST_CASE(
    "across a slot the line goes straight over it; over a wider gap than allowed, straight with a warning")
{
    const auto slot = test::surfaceOf(test::slotPlaneMesh(100.0f, 1.5f, 0.5f));
    const std::vector<glm::vec3> points{{-10, 5, 0}, {10, 5, 0}};
    const FractureLine spanned = traced(*slot, points);
    CHECK(spanned.length() == doctest::Approx(20.0f).epsilon(1e-3));
    for (const BaselineSample& sample : spanned.path) {
        CHECK(std::abs(sample.p.y - 5.0f) < 1e-3f);
        CHECK(std::abs(sample.p.z) < 1e-3f);
    }
    const Expected<FractureLine> unspanned = traceFracture(*slot, points, kNoSpan);
    REQUIRE(unspanned.ok());
    REQUIRE(unspanned->warnings.size() == 1);
    CHECK(unspanned->warnings[0] ==
          "the walk cannot follow the bone from fracture point 1 to point 2: that stretch is drawn straight");
    CHECK(unspanned->length() == doctest::Approx(20.0f).epsilon(1e-4));
}
