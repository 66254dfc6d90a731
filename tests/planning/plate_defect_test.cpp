// A plate the builder made that is not physical: the pipeline checks every
// plate it builds, and one that breaks an invariant loses its shell and fit,
// says why, and is told from a plate refused for a reason of the bone. Its
// report names the invariant, and an export names it and writes the others.
// Such plates are made here by breaking a good plate (a ring moved), the way
// the viewer's worker would hand one over: the builder is not asked to fail.
#include <doctest/doctest.h>

#include "mesh/mesh_io.h"
#include "planning/pipeline/export_plates.h"
#include "planning/pipeline/plate_report.h"
#include "planning/plate_checks.h"
#include "support/synthetic_surfaces.h"
#include "support/test_files.h"

using namespace platefit;
using test::builtinCatalog;

namespace {

std::shared_ptr<const Surface> planeSurface()
{
    return Surface::build(std::make_shared<const TriMesh>(test::planeMesh(100.0f, 1.0f))).value();
}

PlannedPlate plannedAt(const char* article, glm::vec3 centre)
{
    return {article, centre, {1, 0, 0}, {}, BaselineMethod::Walk, 1.0f, true};
}

// The plate as computePlate builds it, then with its third ring moved 2 mm
// along the plate (rings 2 and 3 now 8 mm apart) and checked again.
PlateGeometry brokenPlate(const Surface& surface, const PlannedPlate& planned)
{
    PlateGeometry geometry = test::buildAndCheck(surface, planned);
    ImplantRing& third = geometry.implant->rings[2];
    third.centre += 2.0f * third.direction;
    CHECK_FALSE(keepIfPhysical(*builtinCatalog().find(planned.id), geometry));
    return geometry;
}

} // namespace

TEST_CASE("every plate the pipeline builds is checked, and the check is timed")
{
    const auto plane = planeSurface();
    const PlateGeometry geometry = test::buildAndCheck(*plane, plannedAt("M-4322", {0, 0, 0}));
    CHECK_FALSE(geometry.defect.has_value());
    CHECK(geometry.timings.invariants > 0.0);
    const nlohmann::json report = plateReport(plannedAt("M-4322", {0, 0, 0}), geometry);
    CHECK(report["timings_ms"].contains("invariants"));
    CHECK_FALSE(report.contains("defect"));
}

TEST_CASE("a plate that is not physical loses its shell and fit, and says which invariant broke and where")
{
    const auto plane = planeSurface();
    const PlannedPlate planned = plannedAt("M-4322", {0, 0, 0});
    const PlateGeometry geometry = brokenPlate(*plane, planned);
    CHECK(geometry.problem ==
          "M-4322 is not a physical plate (a defect of the builder, please report it): "
          "rings 2 and 3 are 8.0 mm apart: the pitch is 6.0 mm (5.25 to 6.35 mm allowed)");
    REQUIRE(geometry.defect.has_value());
    CHECK(*geometry.defect == PlateInvariant::Pitch);
    CHECK_FALSE(geometry.implant.has_value());
    CHECK_FALSE(geometry.fit.has_value());
    CHECK(geometry.timings.invariants > 0.0);

    // Its report keeps every field, empty, with the problem and the invariant.
    const nlohmann::json report = plateReport(planned, geometry);
    CHECK(report["problem"] == geometry.problem);
    CHECK(report["defect"] == "pitch");
    CHECK(report["rings"].empty());
    CHECK(report["fit"].is_null());
    CHECK(report["triangles"] == 0);

    // A plate refused for a reason of the bone is no defect.
    const auto holed =
        Surface::build(std::make_shared<const TriMesh>(test::planeWithHoleMesh(100.0f, 8.0f, 1.0f)));
    const PlateGeometry overHole = computePlate(*holed.value(), builtinCatalog(),
                                                plannedAt("M-4322", {11, 0, 0}), PlateRequest{true, false});
    CHECK_FALSE(overHole.problem.empty());
    CHECK_FALSE(overHole.defect.has_value());
    CHECK_FALSE(plateReport(plannedAt("M-4322", {11, 0, 0}), overHole).contains("defect"));
}

TEST_CASE("an export names a plate that is not physical and writes the others")
{
    const auto plane = planeSurface();
    std::vector<ExportPlate> plates{{plannedAt("M-4322", {0, -20, 0}), nullptr},
                                    {plannedAt("M-4138", {0, 0, 0}), nullptr},
                                    {plannedAt("M-4320", {0, 20, 0}), nullptr}};
    // The second as the viewer's worker built it: refused.
    plates[1].built = std::make_shared<const PlateGeometry>(brokenPlate(*plane, plates[1].planned));
    const std::vector<BuiltPlate> built =
        buildPlates(*plane, builtinCatalog(), plates, {}, PlateParts::ShellOnly);
    REQUIRE(built.size() == 3);
    CHECK(built[0].ok());
    CHECK_FALSE(built[1].ok());
    CHECK(built[2].ok());

    const auto dir = test::scratchDir("plate_defect_export");
    PlatesWriter writer({dir / "plates.stl"});
    for (const BuiltPlate& plate : built) {
        REQUIRE(writer.add(plate).ok());
    }
    const auto result = writer.finish();
    REQUIRE(result.ok());
    CHECK(result->platesWritten == 2);
    REQUIRE(result->failed.size() == 1);
    CHECK(result->failed[0].describe().rfind("plate 2 (M-4138): M-4138 is not a physical plate", 0) == 0);
    const auto read = readStl(dir / "plates.stl");
    REQUIRE(read.ok());
    CHECK(read->triangles.size() == built[0].geometry->implant->shell.triangles.size() +
                                        built[2].geometry->implant->shell.triangles.size());
}
