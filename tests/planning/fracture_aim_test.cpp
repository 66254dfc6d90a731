// Plates placed across fracture lines cross them at right angles, on a plane
// and on a cylinder, with straight and curved lines; the second plate of a
// pair lies the given arc length along the line. Every expectation is the
// analytic tangent of the drawn line, never the program's own.
#include <doctest/doctest.h>

#include <cmath>

#include "planning/baseline_checks.h"
#include "planning/fracture/fracture_plates.h"
#include "planning/plate_checks.h"
#include "support/synthetic_surfaces.h"

using namespace platefit;

namespace {

constexpr float kRadius = 30.0f; // of the cylinder (about Z) and of the circle on the plane
constexpr float kRightAngleTolerance = 1.0f;

FractureLine traced(const Surface& surface, const std::vector<glm::vec3>& points)
{
    Expected<FractureLine> line = traceFracture(surface, points, 10.0f);
    REQUIRE_MESSAGE(line.ok(), (line.ok() ? "" : line.error()));
    return std::move(*line);
}

PlannedPlate plate(const std::string& article, glm::vec3 direction)
{
    return {article, {0, 0, 0}, direction, {}, BaselineMethod::Walk, 1.0f, false};
}

// The plate across line 0 near `near`, built as the viewer and CLI build it
// (centred on a gap when there is one) with the line in the request.
PlateGeometry buildAcross(const Surface& surface, const FractureLine& line, glm::vec3 near,
                          const std::string& article = "M-4138")
{
    Expected<PlannedPlate> planned = plateAcross(plate(article, {1, 0, 0}), line, 0, near);
    REQUIRE_MESSAGE(planned.ok(), (planned.ok() ? "" : planned.error()));
    CHECK(planned->across == std::optional<int>(0));
    const std::vector<FractureLine> lines{line};
    return test::buildAndCheck(surface, *planned, true, &lines);
}

// The plate crosses the line's tangent at right angles where it is placed:
// its aim, and the bar between its middle holes.
void checkRightAngle(const PlateGeometry& geometry, const glm::vec3& tangent)
{
    CHECK(std::abs(test::degreesBetween(geometry.placement.direction, tangent) - 90.0f) <=
          kRightAngleTolerance);
    const auto& rings = geometry.implant->rings;
    const glm::vec3 middleBar = rings[rings.size() / 2].centre - rings[rings.size() / 2 - 1].centre;
    CHECK(std::abs(test::degreesBetween(middleBar, tangent) - 90.0f) <= kRightAngleTolerance);
}

glm::vec3 onCylinder(float phi, float z) { return {kRadius * std::cos(phi), kRadius * std::sin(phi), z}; }
glm::vec3 outward(float phi) { return {std::cos(phi), std::sin(phi), 0.0f}; }
glm::vec3 circleTangent(float phi) { return {-std::sin(phi), std::cos(phi), 0.0f}; }

// The polar angle of a point about Z.
float angleOf(const glm::vec3& p) { return std::atan2(p.y, p.x); }

// A circle of radius kRadius about the origin at height z on a plane or around
// the cylinder, from `from` to `to` degrees, a point every `step` degrees.
std::vector<glm::vec3> circlePoints(float z, int from, int to, int step)
{
    std::vector<glm::vec3> points;
    for (int degrees = from; degrees <= to; degrees += step) {
        points.push_back(onCylinder(glm::radians(float(degrees)), z));
    }
    return points;
}

} // namespace

TEST_CASE("plane, straight line: the plate sits on the line's nearest point, at right angles to it")
{
    const auto plane = test::surfaceOf(test::planeMesh(100.0f, 1.0f));
    const glm::vec3 tangent = glm::normalize(glm::vec3(std::cos(0.5f), std::sin(0.5f), 0.0f));
    const FractureLine line = traced(*plane, {-20.0f * tangent, 20.0f * tangent});
    const glm::vec3 near{3.0f, -4.0f, 0.0f};
    const PlateGeometry geometry = buildAcross(*plane, line, near);
    // The foot of the perpendicular from `near` to the line.
    CHECK(glm::distance(geometry.placement.centre, glm::dot(near, tangent) * tangent) < 0.01f);
    checkRightAngle(geometry, tangent);
    CHECK(geometry.warning == "no gap under the plate");
    CHECK(geometry.shift == 0.0f);

    // With no point given, the middle of the line.
    Expected<PlannedPlate> middle = plateAcross(plate("M-4138", {0, 1, 0}), line, 0, std::nullopt);
    REQUIRE(middle.ok());
    CHECK(glm::length(middle->centre) < 0.01f);
    // Of the two ways across, the one nearer the plate's old aim.
    CHECK(glm::dot(middle->direction, glm::vec3(0, 1, 0)) > 0.0f);
}

TEST_CASE("plane, curved line: across a circle drawn a point a degree, the plate is radial")
{
    const auto plane = test::surfaceOf(test::planeMesh(100.0f, 1.0f));
    // The chords of 1 degree stray from the circle's tangent by 0.5 degrees at most.
    const FractureLine line = traced(*plane, circlePoints(0.0f, 0, 90, 1));
    for (const float degrees : {10.0f, 37.5f, 45.0f, 80.0f}) {
        CAPTURE(degrees);
        const float phi = glm::radians(degrees);
        const PlateGeometry geometry = buildAcross(*plane, line, (kRadius + 3.0f) * outward(phi));
        CHECK(glm::distance(geometry.placement.centre, onCylinder(phi, 0.0f)) < 0.05f);
        checkRightAngle(geometry, circleTangent(phi));
    }
}

TEST_CASE("cylinder, straight line along it: the plate goes around, at right angles to the line")
{
    const auto cylinder = test::surfaceOf(test::cylinderMesh({0, 0, 1}, kRadius, 120.0f));
    const FractureLine line = traced(*cylinder, {onCylinder(0.3f, -20.0f), onCylinder(0.3f, 20.0f)});
    const PlateGeometry geometry =
        buildAcross(*cylinder, line, onCylinder(0.3f, 4.0f) + 2.0f * outward(0.3f));
    CHECK(glm::distance(geometry.placement.centre, onCylinder(0.3f, 4.0f)) < 0.05f);
    checkRightAngle(geometry, {0, 0, 1});
    // Around the cylinder: every ring at the height of the centre.
    for (const ImplantRing& ring : geometry.implant->rings) {
        CHECK(std::abs(ring.centre.z - 4.0f) < 0.05f);
    }
}

TEST_CASE("cylinder, curved lines: around it the plate runs along the axis; across a helix, along the other")
{
    const auto cylinder = test::surfaceOf(test::cylinderMesh({0, 0, 1}, kRadius, 120.0f));
    const FractureLine around = traced(*cylinder, circlePoints(5.0f, -40, 40, 20));
    const PlateGeometry axial = buildAcross(*cylinder, around, onCylinder(0.2f, 7.0f));
    CHECK(glm::distance(axial.placement.centre, onCylinder(0.2f, 5.0f)) < 0.05f);
    checkRightAngle(axial, circleTangent(0.2f));
    CHECK(test::degreesBetween(axial.placement.direction, {0, 0, 1}) < kRightAngleTolerance);

    // The helix z = r phi at 45 degrees, drawn a point every 0.2 rad.
    std::vector<glm::vec3> points;
    for (int k = -3; k <= 3; ++k) {
        points.push_back(onCylinder(0.2f * float(k), kRadius * 0.2f * float(k)));
    }
    const FractureLine helix = traced(*cylinder, points);
    for (const float phi : {-0.25f, 0.0f, 0.1f, 0.4f}) {
        CAPTURE(phi);
        const PlateGeometry geometry = buildAcross(*cylinder, helix, onCylinder(phi, kRadius * phi));
        CHECK(glm::distance(geometry.placement.centre, onCylinder(phi, kRadius * phi)) < 0.05f);
        const glm::vec3 tangent = glm::normalize(circleTangent(phi) + glm::vec3(0, 0, 1));
        checkRightAngle(geometry, tangent);
        // Along the other helix through the point, which descends at 45 degrees.
        const glm::vec3 other = glm::normalize(circleTangent(phi) - glm::vec3(0, 0, 1));
        CHECK(std::min(test::degreesBetween(geometry.placement.direction, other),
                       test::degreesBetween(geometry.placement.direction, -other)) < kRightAngleTolerance);
    }
}

TEST_CASE("the parallel plate lies the given arc length along the line, across it there, either side")
{
    const auto cylinder = test::surfaceOf(test::cylinderMesh({0, 0, 1}, kRadius, 120.0f));
    const FractureLine around = traced(*cylinder, circlePoints(5.0f, -60, 60, 10));
    Expected<PlannedPlate> first =
        plateAcross(plate("M-4320", {0, 0, -1}), around, 0, onCylinder(0.0f, 0.0f));
    REQUIRE(first.ok());
    first->kept = true;
    for (const float offset : {kParallelOffsetMm, -kParallelOffsetMm, 25.0f}) {
        CAPTURE(offset);
        Expected<PlannedPlate> second = parallelPlate(*first, around, 0, offset);
        REQUIRE_MESSAGE(second.ok(), (second.ok() ? "" : second.error()));
        CHECK(second->id == "M-4320");
        CHECK_FALSE(second->kept);
        CHECK(second->across == std::optional<int>(0));
        // Arc length around the circle from the first plate's centre.
        CHECK(std::abs(kRadius * (angleOf(second->centre) - angleOf(first->centre)) - offset) < 0.5f);
        CHECK(std::abs(second->centre.z - 5.0f) < 0.05f);
        // Across the line there, turned the way the first plate is.
        CHECK(test::degreesBetween(second->direction, {0, 0, -1}) < kRightAngleTolerance);
        const std::vector<FractureLine> lines{around};
        checkRightAngle(test::buildAndCheck(*cylinder, *second, true, &lines),
                        circleTangent(angleOf(second->centre)));
    }
    // 62.8 mm of line, the first plate at its middle.
    const Expected<PlannedPlate> past = parallelPlate(*first, around, 0, 40.0f);
    REQUIRE_FALSE(past.ok());
    CHECK(past.error() ==
          "fracture 1 is 62.8 mm long: 40.0 mm along it from the plate is past its last point");
    CHECK(parallelPlate(*first, around, 0, -40.0f).error().find("past its first point") != std::string::npos);

    // On a plane, along a circle drawn a point a degree: still the arc length.
    const auto plane = test::surfaceOf(test::planeMesh(100.0f, 1.0f));
    const FractureLine arc = traced(*plane, circlePoints(0.0f, 0, 90, 1));
    Expected<PlannedPlate> onPlane = plateAcross(plate("M-4138", {1, 0, 0}), arc, 0, glm::vec3(20, 20, 0));
    REQUIRE(onPlane.ok());
    Expected<PlannedPlate> beside = parallelPlate(*onPlane, arc, 0, kParallelOffsetMm);
    REQUIRE(beside.ok());
    const float phi = angleOf(beside->centre);
    CHECK(std::abs(kRadius * (phi - glm::radians(45.0f)) - kParallelOffsetMm) < 0.5f);
    CHECK(std::abs(test::degreesBetween(beside->direction, circleTangent(phi)) - 90.0f) <=
          kRightAngleTolerance);
}

TEST_CASE("a line of one point has no way across")
{
    const auto plane = test::surfaceOf(test::planeMesh(100.0f, 1.0f));
    const FractureLine single = traced(*plane, {{1, 2, 0}});
    const Expected<PlannedPlate> planned = plateAcross(plate("M-4138", {1, 0, 0}), single, 2, std::nullopt);
    REQUIRE_FALSE(planned.ok());
    CHECK(planned.error() == "fracture 3 has one point: a plate crosses a line of two or more");
}
