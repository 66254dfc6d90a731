// Shaped plates (L, T, Y, X, double-Y, curved) laid on bones of known shape:
// flat on a plane, bent around a cylinder, on a sphere with their bars'
// lengths and arms' angles kept, counted across a slot, and the compression
// bend. The expectations come from the layouts and the surfaces' geometry.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>

#include "mesh/unit_vector.h"
#include "planning/baseline_checks.h"
#include "planning/plate_checks.h"
#include "support/synthetic_surfaces.h"

using namespace platefit;

namespace {

PlannedPlate plateAt(const std::string& id, const glm::vec3& centre, const glm::vec3& direction)
{
    return PlannedPlate{id, centre, direction, {}, BaselineMethod::Walk, 1.0f, false};
}

std::vector<const PlateSpec*> shapedPlates()
{
    std::vector<const PlateSpec*> shaped;
    for (const PlateSpec& plate : test::builtinCatalog().plates()) {
        if (!plate.straight()) {
            shaped.push_back(&plate);
        }
    }
    REQUIRE(shaped.size() == 7);
    return shaped;
}

// The layout's point (x, y) laid flat on the plane z = 0 with the plate's +x
// along `axis` (unit, in the plane): +y is +Z x axis.
glm::vec3 onPlane(const glm::vec2& layout, const glm::vec3& centre, const glm::vec3& axis)
{
    return centre + layout.x * axis + layout.y * glm::cross(glm::vec3(0, 0, 1), axis);
}

// The angle at vertex v between the directions toward a and b, in v's tangent
// plane (normal n): for a sphere, the angle between the great circles.
float angleAt(const glm::vec3& v, const glm::vec3& n, const glm::vec3& a, const glm::vec3& b)
{
    return glm::degrees(angleBetween(perpendicularTo(a - v, n), perpendicularTo(b - v, n)));
}

float layoutAngle(const PlateLayout& layout, int v, int a, int b)
{
    const glm::vec2 u = glm::normalize(layout.vertex(a) - layout.vertex(v));
    const glm::vec2 w = glm::normalize(layout.vertex(b) - layout.vertex(v));
    return glm::degrees(std::acos(std::clamp(glm::dot(u, w), -1.0f, 1.0f)));
}

// |a - b| <= tolerance, said with both numbers when not.
#define CHECK_WITHIN(a, b, tolerance)                                                                        \
    do {                                                                                                     \
        const double checkedA = (a), checkedB = (b);                                                         \
        CAPTURE(checkedA);                                                                                   \
        CAPTURE(checkedB);                                                                                   \
        CHECK(std::abs(checkedA - checkedB) <= (tolerance));                                                 \
    } while (false)

} // namespace

TEST_CASE("shaped plates on a plane lie flat: every hole where the layout puts it, no gap, no bend; they fit")
{
    const auto plane = test::surfaceOf(test::planeMesh(120.0f, 1.0f));
    const glm::vec3 centre(2.0f, -3.0f, 0.0f);
    const glm::vec3 axis = glm::normalize(glm::vec3(1.0f, 1.0f, 0.0f));
    for (const PlateSpec* plate : shapedPlates()) {
        CAPTURE(plate->id);
        const PlateGeometry built = test::buildAndCheck(*plane, plateAt(plate->id, centre, axis));
        REQUIRE(built.implant);
        const Implant& implant = *built.implant;
        REQUIRE(implant.rings.size() == plate->layout.holes.size());
        for (std::size_t i = 0; i < implant.rings.size(); ++i) {
            CAPTURE(i);
            CHECK(glm::distance(implant.rings[i].centre, onPlane(plate->layout.holes[i], centre, axis)) <=
                  0.02f);
            CHECK(glm::dot(implant.rings[i].normal, glm::vec3(0, 0, 1)) > 0.99999f);
        }
        for (std::size_t i = 0; i < implant.rings.size(); ++i) {
            for (std::size_t j = i + 1; j < implant.rings.size(); ++j) {
                CHECK_WITHIN(glm::distance(implant.rings[i].centre, implant.rings[j].centre),
                             glm::distance(plate->layout.holes[i], plate->layout.holes[j]), 0.02);
            }
        }
        const Fit& fit = *built.fit;
        CHECK(fit.maxGapMm <= 0.02f);
        CHECK(fit.maxPenetrationMm <= 0.02f);
        REQUIRE(fit.bridges.size() == plate->layout.bars.size());
        for (const BridgeFit& bar : fit.bridges) {
            CHECK(bar.bendDeg <= 0.1f);
            CHECK(bar.twistDeg <= 0.1f);
        }
        CHECK(fit.verdict == Verdict::Fits);
    }
}

TEST_CASE("L4-left's short arm is on the plate's left (+y), L4-right's on its right")
{
    const auto plane = test::surfaceOf(test::planeMesh(120.0f, 1.0f));
    for (const auto& [id, side] : {std::pair{"L4-left", 1.0f}, std::pair{"L4-right", -1.0f}}) {
        CAPTURE(id);
        const PlateGeometry built = test::buildAndCheck(*plane, plateAt(id, {0, 0, 0}, {1, 0, 0}));
        // With +x along X on a bone facing +Z, the plate's left is +Y.
        CHECK_WITHIN(built.implant->rings[3].centre.y, 6.0f * side, 0.02);
    }
}

TEST_CASE("a T plate on a cylinder, its bar along the axis: the bar stays straight, the stem bends around")
{
    // Around a cylinder of radius R a ring pitch p apart turns by p / R; the
    // system bends a 1 mm bar by at most 1 / 3 rad (its 3 mm radius), so a
    // 15 mm cylinder (22.9 deg a pitch) is more than it follows and a 30 mm
    // one (11.5 deg) is not.
    const PlateSpec& plate = *test::builtinCatalog().find("T5");
    for (const float radius : {30.0f, 15.0f}) {
        CAPTURE(radius);
        const auto cylinder = test::surfaceOf(test::cylinderMesh({1, 0, 0}, radius, 80.0f, 512));
        const PlateGeometry built = test::buildAndCheck(*cylinder, plateAt("T5", {0, 0, radius}, {1, 0, 0}));
        const Fit& fit = *built.fit;
        const Implant& implant = *built.implant;
        // Bars 1 and 2 join holes 1-2 and 2-3 along the axis; bars 3 and 4 are the stem.
        CHECK(fit.bridges[0].bendDeg <= 0.5f);
        CHECK(fit.bridges[1].bendDeg <= 0.5f);
        const float pitchTurn = glm::degrees(6.0f / radius);
        const float most = glm::degrees((6.0f - plate.ringOuterDiameter) / plate.system.minBendRadius);
        for (const std::size_t stem : {2u, 3u}) {
            CAPTURE(stem);
            if (pitchTurn < most) {
                CHECK_WITHIN(fit.bridges[stem].bendDeg, pitchTurn, 0.5);
                CHECK_FALSE(fit.bridges[stem].atLimit);
            } else {
                CHECK(fit.bridges[stem].bendDeg <= most + 0.5f);
                CHECK(fit.bridges[stem].atLimit);
            }
        }
        // The bar across lies on the cylinder's top line; the stem's holes on
        // the cylinder where it can follow it.
        for (const int hole : {0, 1, 2}) {
            CHECK_WITHIN(implant.rings[std::size_t(hole)].centre.z, radius, 0.05);
        }
        if (pitchTurn < most) {
            for (const int hole : {3, 4}) {
                const glm::vec3 c = implant.rings[std::size_t(hole)].centre;
                CHECK_WITHIN(std::hypot(c.y, c.z), radius, 0.05);
            }
        }
    }
}

TEST_CASE("shaped plates on a sphere: holes on it, bars their layout length, arms at the layout's angles")
{
    constexpr float kRadius = 50.0f;
    const auto sphere = test::surfaceOf(test::sphereMesh(kRadius, 6));
    const glm::vec3 top(0.0f, 0.0f, kRadius);
    for (const PlateSpec* plate : shapedPlates()) {
        CAPTURE(plate->id);
        const PlateGeometry built = test::buildAndCheck(*sphere, plateAt(plate->id, top, {1, 0, 0}));
        const Implant& implant = *built.implant;
        for (const ImplantRing& ring : implant.rings) {
            CHECK_WITHIN(glm::length(ring.centre), kRadius, 0.05);
        }
        const PlateLayout& layout = plate->layout;
        for (const std::array<int, 2>& bar : layout.bars) {
            const float apart = glm::distance(implant.vertex(bar[0]).centre, implant.vertex(bar[1]).centre);
            const float pitch = glm::distance(layout.vertex(bar[0]), layout.vertex(bar[1]));
            CHECK_WITHIN(apart, pitch, 0.02 * pitch);
        }
        // At every vertex with two bars or more, each pair of arms.
        for (int v = 0; v < layout.vertices(); ++v) {
            std::vector<int> arms;
            for (const std::array<int, 2>& bar : layout.bars) {
                if (bar[0] == v || bar[1] == v) {
                    arms.push_back(bar[0] == v ? bar[1] : bar[0]);
                }
            }
            const ImplantRing& at = implant.vertex(v);
            for (std::size_t a = 0; a < arms.size(); ++a) {
                for (std::size_t b = a + 1; b < arms.size(); ++b) {
                    CAPTURE(v);
                    CHECK_WITHIN(angleAt(at.centre, glm::normalize(at.centre), implant.vertex(arms[a]).centre,
                                         implant.vertex(arms[b]).centre),
                                 layoutAngle(layout, v, arms[a], arms[b]), 1.0);
                }
            }
        }
    }
}

TEST_CASE("a Y and an X plate across a slot: their holes counted on each side of its line by hand")
{
    constexpr float kSlotHalfWidth = 1.5f;
    const auto slot = test::surfaceOf(test::slotPlaneMesh(100.0f, kSlotHalfWidth, 0.5f));
    Expected<FractureLine> line = traceFracture(
        *slot, {{-kSlotHalfWidth, -20, 0}, {-kSlotHalfWidth, 0, 0}, {-kSlotHalfWidth, 20, 0}}, 10.0f);
    REQUIRE_MESSAGE(line.ok(), (line.ok() ? "" : line.error()));
    const std::vector<FractureLine> lines{std::move(*line)};
    // Along +Y with the bone's normal +Z the line's left is -X. Y5 turned to
    // -x: its junction at x = -3 and its arms' holes at x = -7.2 on the left,
    // its stem's at x = 3 and 9 on the right. X4 with its node at x = 2: the
    // holes at x = -3 on the left, at x = 7 on the right.
    const struct {
        const char* id;
        glm::vec3 centre, axis;
        int left, right;
    } cases[] = {{"Y5", {-3, 0, 0}, {-1, 0, 0}, 3, 2}, {"X4", {2, 0, 0}, {1, 0, 0}, 2, 2}};
    for (const auto& c : cases) {
        CAPTURE(c.id);
        PlannedPlate planned = plateAt(c.id, c.centre, c.axis);
        planned.across = 0;
        const PlateGeometry built = test::buildAndCheck(*slot, planned, false, &lines);
        REQUIRE(built.fit->fracture);
        const FractureSides& sides = *built.fit->fracture;
        CHECK(sides.left == c.left);
        CHECK(sides.right == c.right);
        for (std::size_t i = 0; i < built.implant->rings.size(); ++i) {
            CAPTURE(i);
            CHECK(sides.side[i] == (built.implant->rings[i].centre.x < -kSlotHalfWidth ? 1 : -1));
        }
    }
}

TEST_CASE(
    "the compression bend on a plane: the middle 1.5 mm off the bone, the end holes on it, no worse a fit")
{
    const auto plane = test::surfaceOf(test::planeMesh(120.0f, 1.0f));
    // M-4322: its end rings flat on the bone, its four inner ones arched up.
    // (M-4138's two inner rings and three 1 mm bars bent at most 18 deg each
    // reach about 0.8 mm with its end rings flat.)
    for (const char* id : {"M-4322"}) {
        CAPTURE(id);
        PlannedPlate planned = plateAt(id, {0, 0, 0}, {1, 0, 0});
        const PlateGeometry flat = test::buildAndCheck(*plane, planned);
        planned.offsetMm = 1.5f;
        const PlateGeometry bent = test::buildAndCheck(*plane, planned);
        const Implant& implant = *bent.implant;
        const PlateSpec& plate = *test::builtinCatalog().find(id);
        // The middle: its middle bar's underside.
        const ImplantBridge& middle = implant.bridges[implant.bridges.size() / 2];
        CHECK_WITHIN(middle.frames[middle.frames.size() / 2].p.z, 1.5, 0.1);
        // End holes: those with one bar.
        for (int h = 0; h < plate.holes(); ++h) {
            int bars = 0;
            for (const std::array<int, 2>& bar : plate.layout.bars) {
                bars += bar[0] == h || bar[1] == h;
            }
            if (bars == 1) {
                CAPTURE(h);
                CHECK(bent.fit->rings[std::size_t(h)].gapMm <= 0.05f);
            }
        }
        CHECK(int(bent.fit->verdict) <= int(flat.fit->verdict));
        // Measured against the arch it is meant to have: only its flat rings'
        // ends stand off it, by their sagitta on it (2.5^2 / (2 x 26 mm), and a
        // little for its height set from the middle).
        CHECK(bent.fit->maxGapMm <= 0.3f);
    }
}
