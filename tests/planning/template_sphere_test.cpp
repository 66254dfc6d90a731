// A bending template of one plate on a sphere of radius 50: one closed shell;
// its top is the sphere (every vertex off the base is on it, or on the seat's
// rim 0.4 mm above it); its volume is the sphere's, within the margin of the
// footprint, above the base plane, integrated over that plane here; the base
// is flat, 3 mm below the top's lowest point; and the rings stand off it by
// their gaps. With pilot holes, each runs along its screw's axis.
#include <doctest/doctest.h>

#include <cmath>
#include <set>

#include "mesh/mesh_topology.h"
#include "planning/baseline_checks.h"
#include "planning/plate_checks.h"
#include "planning/template/plate_footprint.h"
#include "planning/template_checks.h"
#include "support/synthetic_surfaces.h"

using namespace platefit;

namespace {

constexpr float kRadius = 50.0f;

// The volume between the sphere's cap within margin of the footprint (plus the
// seat's rim on it) and the base plane, by summing columns over a grid in the
// base plane.
double columnsVolume(const PlateFootprint& footprint, const TemplateSolid& solid, float margin)
{
    const glm::vec3 up = solid.up;
    const glm::vec3 e1 =
        glm::normalize(glm::cross(up, std::abs(up.x) < 0.9f ? glm::vec3(1, 0, 0) : glm::vec3(0, 1, 0)));
    const glm::vec3 e2 = glm::cross(up, e1);
    constexpr double kStep = 0.05;
    const double reach = footprint.reach + margin;
    double volume = 0.0;
    for (double u = -reach; u <= reach; u += kStep) {
        for (double v = -reach; v <= reach; v += kStep) {
            const double across = u * u + v * v;
            if (across >= double(kRadius) * kRadius) {
                continue;
            }
            const double height = std::sqrt(double(kRadius) * kRadius - across);
            const glm::vec3 onSphere = float(u) * e1 + float(v) * e2 + float(height) * up;
            const float distance = footprint.distance(onSphere);
            if (distance <= margin) {
                volume += kStep * kStep * (height - solid.baseLevel + seatRimHeight(distance));
            }
        }
    }
    return volume;
}

} // namespace

TEST_CASE("a template on a sphere is the sphere under the plate, closed by walls down to a flat base")
{
    const auto sphere = test::surfaceOf(test::sphereMesh(kRadius, 6));
    const std::vector<PlannedPlate> planned{
        {"M-4138", {0.0f, 0.0f, kRadius}, {1.0f, 0.0f, 0.0f}, {}, BaselineMethod::Walk, 1.0f, true}};
    const auto built = test::buildPlatesFor(*sphere, planned);
    const TemplateOptions options{6.0f, 3.0f};
    const auto templates = test::templatesOf(*sphere, planned, built, options);
    REQUIRE(templates.size() == 1);
    const TemplateSolid& solid = templates[0].solid;
    test::checkPrintable(solid.mesh);
    CHECK(templates[0].plates == std::vector<std::size_t>{1});
    // By symmetry the mean plane faces the plate's centre, which is at the top.
    CHECK(test::degreesBetween(solid.up, {0.0f, 0.0f, 1.0f}) < 0.5f);

    // The label's corners are on the wall or in it (template_label_test).
    REQUIRE(solid.label);
    CHECK(solid.label->text == "1");
    std::set<std::uint32_t> label;
    for (std::size_t t = solid.label->first; t < solid.label->end; ++t) {
        label.insert({solid.mesh.triangles[t].x, solid.mesh.triangles[t].y, solid.mesh.triangles[t].z});
    }
    float lowestTop = kRadius;
    std::size_t onSphere = 0, onRim = 0, onBase = 0;
    for (std::uint32_t v = 0; v < solid.mesh.positions.size(); ++v) {
        const glm::vec3 p = solid.mesh.positions[v];
        const float off = glm::length(p) - kRadius;
        if (std::abs(glm::dot(p, solid.up) - solid.baseLevel) < 1e-3f || label.count(v) != 0) {
            ++onBase;
        } else if (std::abs(off) <= 0.01f) {
            ++onSphere;
            lowestTop = std::min(lowestTop, glm::dot(p, solid.up));
        } else {
            CAPTURE(off);
            CHECK((off > 0.0f && off <= kSeatRimHeightMm + 0.01f)); // the seat's rim, else off the sphere
            ++onRim;
        }
    }
    CHECK(onSphere > 1000);
    CHECK(onRim > 100);
    CHECK(onBase > 50);
    CHECK(solid.baseLevel == doctest::Approx(lowestTop - options.baseMm).epsilon(1e-4));
    CHECK(templates[0].solid.holesFilled == 0);

    const PlateFootprint footprint =
        plateFootprint(*test::builtinCatalog().find("M-4138"), *built[0].implant);
    const double expected = columnsVolume(footprint, solid, options.marginMm);
    const double volume = checkShell(solid.mesh).volume;
    MESSAGE("template volume " << volume << " mm^3, columns over the base " << expected << " mm^3, error "
                               << 100.0 * (volume - expected) / expected << "%");
    CHECK(std::abs(volume - expected) <= 0.02 * expected);

    test::checkRingsStandOffByTheirGap(solid.mesh, built[0]);
}

TEST_CASE("the seat's rim rises over its ramps to 0.4 mm in a band 0.6 mm wide around the footprint")
{
    const float foot = kSeatRimFootMm;
    CHECK(seatRimHeight(-1.0f) == 0.0f);
    CHECK(seatRimHeight(0.0f) == 0.0f);
    CHECK(seatRimHeight(foot) == 0.0f);
    CHECK(seatRimHeight(foot + 0.05f) == doctest::Approx(0.2f));
    CHECK(seatRimHeight(foot + 0.1f) == doctest::Approx(0.4f));
    CHECK(seatRimHeight(foot + 0.3f) == doctest::Approx(0.4f));
    CHECK(seatRimHeight(foot + 0.55f) == doctest::Approx(0.2f));
    CHECK(seatRimHeight(foot + 0.6f) == doctest::Approx(0.0f));
    CHECK(seatRimHeight(2.0f) == 0.0f);
}

TEST_CASE("pilot holes on a sphere run along each screw's axis through the template, 1.5 mm across")
{
    const auto sphere = test::surfaceOf(test::sphereMesh(kRadius, 6));
    // One plate on top, one 15 degrees down the side: its screw axes lean
    // from the template's mean plane.
    const float tilt = glm::radians(15.0f);
    const std::vector<PlannedPlate> planned{
        {"M-4138", {0.0f, 0.0f, kRadius}, {1.0f, 0.0f, 0.0f}, {}, BaselineMethod::Walk, 1.0f, true},
        {"M-4322",
         {0.0f, kRadius * std::sin(tilt), kRadius * std::cos(tilt)},
         {1.0f, 0.0f, 0.0f},
         {},
         BaselineMethod::Walk,
         1.0f,
         true}};
    const auto built = test::buildPlatesFor(*sphere, planned);
    const auto templates = test::templatesOf(*sphere, planned, built, {6.0f, 3.0f, true});
    REQUIRE(templates.size() == 1);
    test::checkPrintable(templates[0].solid.mesh);
    test::checkPilotHoles(templates[0], built);
    // On the sphere every axis reaches the base well inside the outline: no hole is blind.
    for (const PilotHoleWall& wall : templates[0].solid.pilotHoles) {
        CHECK_MESSAGE(wall.blind == BlindReason::None, wall.described());
    }
    CHECK(templates[0].solid.holesFilled == 0);
    // The second plate's holes lean from the base's normal as the sphere does
    // there (the base faces between the two plates, base_direction.h).
    for (const ImplantRing& ring : built[1].implant->rings) {
        CHECK(test::degreesBetween(-ring.screwAxis, templates[0].solid.up) > 2.0f);
    }
}
