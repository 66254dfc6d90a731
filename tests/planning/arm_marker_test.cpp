// A shaped plate's arm end dragged sideways on a plane: the arm's path is
// aimed so its end ring lands on the marker (as far as its bars can turn in
// the plane) while the other arms keep the layout's places, the plate stays a
// physical part and flat on the plane. The expectations come from the layout,
// the plane and the system's bend radius.
#include <doctest/doctest.h>

#include <glm/gtc/quaternion.hpp>

#include <cmath>

#include "planning/baseline_checks.h"
#include "planning/plate/shaped_implant.h"
#include "planning/plate_checks.h"
#include "support/synthetic_surfaces.h"

using namespace platefit;

namespace {

const glm::vec3 kUp(0.0f, 0.0f, 1.0f);

// The layout's point (x, y) on the plane z = 0, the plate's +x along `axis`.
glm::vec3 onPlane(const glm::vec2& layout, const glm::vec3& centre, const glm::vec3& axis)
{
    return centre + layout.x * axis + layout.y * glm::cross(kUp, axis);
}

PlannedPlate plateAt(const std::string& id, const glm::vec3& centre, const glm::vec3& axis,
                     std::vector<ArmMarker> markers = {})
{
    PlannedPlate planned{id, centre, axis, {}, BaselineMethod::Walk, 1.0f, false};
    planned.armMarkers = std::move(markers);
    return planned;
}

// `point` turned by `degrees` about `pivot` in the plane.
glm::vec3 turnedAbout(const glm::vec3& point, const glm::vec3& pivot, float degrees)
{
    return pivot + glm::angleAxis(glm::radians(degrees), kUp) * (point - pivot);
}

// The end ring's angle about the junction, from the layout's end to where it
// landed, in the plane (degrees, counter-clockwise seen from above).
float turnAbout(const glm::vec3& junction, const glm::vec3& from, const glm::vec3& to)
{
    return glm::degrees(std::atan2(glm::dot(glm::cross(from - junction, to - junction), kUp),
                                   glm::dot(from - junction, to - junction)));
}

} // namespace

TEST_CASE(
    "Y5 on a plane with an arm's end dragged sideways: that end ring lands near the marker, the rest stays")
{
    const auto plane = test::surfaceOf(test::planeMesh(120.0f, 1.0f));
    const PlateSpec& plate = *test::builtinCatalog().find("Y5");
    const glm::vec3 centre(2.0f, -3.0f, 0.0f);
    const glm::vec3 axis = glm::normalize(glm::vec3(1.0f, 1.0f, 0.0f));
    const glm::vec3 junction = onPlane(plate.layout.holes[2], centre, axis);
    const PlateGeometry straight = test::buildAndCheck(*plane, plateAt("Y5", centre, axis));
    REQUIRE(straight.implant);
    // Hole 4 and 5 (index 3, 4): one bar of 1 mm between rings of 5 mm; hole 1 (index 0): the stem, two bars.
    for (const int hole : {3, 4, 0}) {
        for (const float degrees : {-8.0f, -4.0f, 4.0f, 8.0f}) {
            CAPTURE(hole);
            CAPTURE(degrees);
            const glm::vec3 end = onPlane(plate.layout.holes[std::size_t(hole)], centre, axis);
            const glm::vec3 marker = turnedAbout(end, junction, degrees);
            // buildAndCheck: the plate passed plate_invariants (computePlate refuses one that does not).
            const PlateGeometry bent =
                test::buildAndCheck(*plane, plateAt("Y5", centre, axis, {{hole, marker}}));
            const Implant& implant = *bent.implant;
            const glm::vec3 landed = implant.rings[std::size_t(hole)].centre;
            // The arm's chord keeps the marker's angle: it is aimed until it does.
            CHECK(std::abs(turnAbout(junction, end, landed) - degrees) < 0.1f);
            // Its length is the arm's, bent: its heading turns from the junction's
            // port (0) to about twice the chord's angle at its end ring, so it stays
            // within `degrees` of the chord and the chord is at least L cos(degrees).
            const float length = glm::distance(end, junction);
            const float shortBy = length * (1.0f - std::cos(glm::radians(degrees)));
            CHECK(glm::distance(landed, marker) <= shortBy + 0.02f);
            CHECK(glm::distance(landed, junction) >= length - shortBy - 0.02f);
            for (std::size_t i = 0; i < implant.rings.size(); ++i) {
                CAPTURE(i);
                CHECK(std::abs(implant.rings[i].centre.z) < 1e-3f); // on the plane
                if (int(i) != hole && !(hole == 0 && i == 1)) {     // the stem's middle hole bends with it
                    CHECK(glm::distance(implant.rings[i].centre, straight.implant->rings[i].centre) < 1e-3f);
                }
            }
            CHECK(bent.fit->maxGapMm <= 0.02f);
            CHECK(bent.fit->maxPenetrationMm <= 0.02f);
        }
    }
}

TEST_CASE("an arm's end dragged farther than its bars can turn goes as far as they allow, a physical plate")
{
    const auto plane = test::surfaceOf(test::planeMesh(120.0f, 1.0f));
    const PlateSpec& plate = *test::builtinCatalog().find("Y5");
    const glm::vec3 centre(0.0f), axis(1.0f, 0.0f, 0.0f);
    const glm::vec3 end = onPlane(plate.layout.holes[3], centre, axis);
    const glm::vec3 near = turnedAbout(end, centre, 8.0f), far = turnedAbout(end, centre, 30.0f);
    const PlateGeometry atNear = test::buildAndCheck(*plane, plateAt("Y5", centre, axis, {{3, near}}));
    const PlateGeometry atFar = test::buildAndCheck(*plane, plateAt("Y5", centre, axis, {{3, far}}));
    // The 1 mm bar turns in the plane at most by its length over the system's
    // smallest bend radius (1 / 3 rad, 19 degrees): its end ring turns about
    // half that about the junction, beyond 8 degrees and short of 30.
    const float reached = turnAbout(centre, end, atFar.implant->rings[3].centre);
    CHECK(reached > turnAbout(centre, end, atNear.implant->rings[3].centre));
    CHECK(reached < 12.0f);
    CHECK(atFar.fit->maxGapMm <= 0.02f);
}
