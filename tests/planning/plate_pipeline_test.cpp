// The planned-plate pipeline on synthetic surfaces: the centre is snapped, the
// baseline covers the plate plus 1 mm each side, the shell is built, and every
// failure is explained.
#include <doctest/doctest.h>

#include <cmath>

#include "mesh/mesh_topology.h"
#include "planning/pipeline/plate_pipeline.h"
#include "support/synthetic_surfaces.h"

using namespace platefit;

namespace {

std::shared_ptr<const Surface> surfaceOf(TriMesh mesh)
{
    return Surface::build(std::make_shared<const TriMesh>(std::move(mesh))).value();
}

} // namespace

TEST_CASE("the baseline covers half the plate's length plus 1 mm")
{
    PlateSpec plate;
    plate.pitches = {6, 6, 6, 6, 6};
    plate.ringOuterDiameter = 5.0f;
    CHECK(baselineHalfLength(plate) == doctest::Approx(35.0f / 2 + 1));

    const Placement placement{{1, 2, 3}, {0, 0, 1}, {0, 1, 0}};
    PlannedPlate planned{"M-4322", {1, 2, 3}, {0, 1, 0}, {{2.0f, {1, 4, 3}}}, BaselineMethod::Cascade,
                         0.5f,     true};
    const Catalog catalog = Catalog::builtin().value();
    const BaselineRequest request = baselineRequestFor(catalog, plate, placement, planned);
    CHECK(request.halfLength == doctest::Approx(18.5f));
    CHECK(request.accuracy == 0.5f);
    CHECK(request.method == BaselineMethod::Cascade);
    REQUIRE(request.markers.size() == 1);
    CHECK(request.markers[0].s == 2.0f);
    CHECK(request.placement.direction == placement.direction);
}

TEST_CASE("a plate placed above a sphere is snapped onto it and built closed")
{
    const Catalog catalog = Catalog::builtin().value();
    const auto sphere = surfaceOf(test::sphereMesh(50.0f, 6));
    const PlannedPlate planned{"M-4322", {0, 0, 53}, {1, 0, 0}, {}, BaselineMethod::Walk, 1.0f, true};
    const PlateGeometry geometry = computePlate(*sphere, catalog, planned, true);
    REQUIRE_MESSAGE(geometry.problem.empty(), geometry.problem);
    CHECK(glm::length(geometry.placement.centre) == doctest::Approx(50.0f).epsilon(1e-3));
    CHECK(geometry.placement.normal.z == doctest::Approx(1.0f).epsilon(1e-3));
    CHECK(std::abs(geometry.placement.direction.x) == doctest::Approx(1.0f).epsilon(1e-3));
    REQUIRE(geometry.implant.has_value());
    CHECK(geometry.implant->rings.size() == 6);
    CHECK(checkShell(geometry.implant->shell).closedOutward());
    const float half = baselineHalfLength(*catalog.find("M-4322"));
    CHECK(geometry.baseline.samples.front().s <= -half + 1e-3f);
    CHECK(geometry.baseline.samples.back().s >= half - 1e-3f);
    for (const BaselineSample& sample : geometry.baseline.samples) {
        CHECK(glm::length(sample.p) == doctest::Approx(50.0f).epsilon(2e-4));
    }
}

TEST_CASE("without the shell only the baseline is traced")
{
    const Catalog catalog = Catalog::builtin().value();
    const auto sphere = surfaceOf(test::sphereMesh(50.0f, 6));
    const PlannedPlate planned{"M-4138", {0, 50, 0}, {0, 0, 1}, {}, BaselineMethod::Walk, 1.0f, false};
    const PlateGeometry geometry = computePlate(*sphere, catalog, planned, false);
    CHECK(geometry.problem.empty());
    CHECK_FALSE(geometry.implant.has_value());
    CHECK(geometry.baseline.complete());
    CHECK(geometry.timings.implant == 0.0);
}

TEST_CASE("an unknown plate and a plate over a hole are explained, not built")
{
    const Catalog catalog = Catalog::builtin().value();
    // A hole 16 mm across: wider than the catalog's largest span (10 mm).
    const auto plane = surfaceOf(test::planeWithHoleMesh(100.0f, 8.0f, 1.0f));
    const PlannedPlate unknown{"M-0000", {25, 25, 0}, {1, 0, 0}, {}, BaselineMethod::Walk, 1.0f, true};
    const PlateGeometry noPlate = computePlate(*plane, catalog, unknown, true);
    CHECK(noPlate.problem.find("M-0000") != std::string::npos);
    CHECK_FALSE(noPlate.implant.has_value());

    // 11 mm from the hole's centre along X: the hole's rim is 3 mm away toward -D.
    const PlannedPlate overHole{"M-4322", {11, 0, 0}, {1, 0, 0}, {}, BaselineMethod::Walk, 1.0f, true};
    const PlateGeometry geometry = computePlate(*plane, catalog, overHole, true);
    CHECK_FALSE(geometry.implant.has_value());
    CHECK(geometry.problem.find("surface ends") != std::string::npos);
    REQUIRE(geometry.baseline.end.has_value());
    CHECK(geometry.baseline.end->side == -1);
    CHECK(geometry.baseline.end->distance == doctest::Approx(3.0f).epsilon(0.2));
}
