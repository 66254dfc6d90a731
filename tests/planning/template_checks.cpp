// Shared steps of the bending template tests (see template_checks.h).
#include "planning/template_checks.h"

#include <doctest/doctest.h>

#include "mesh/mesh_topology.h"
#include "mesh/self_intersection.h"
#include "planning/baseline_checks.h"
#include "planning/plate_checks.h"

namespace platefit::test {

std::vector<PlateGeometry> buildPlatesFor(const Surface& bone, const std::vector<PlannedPlate>& planned)
{
    std::vector<PlateGeometry> built;
    for (const PlannedPlate& plate : planned) {
        built.push_back(buildAndCheck(bone, plate));
    }
    return built;
}

std::vector<BendingTemplate> templatesOf(const Surface& bone, const std::vector<PlannedPlate>& planned,
                                         const std::vector<PlateGeometry>& built,
                                         const TemplateOptions& options)
{
    std::vector<TemplatePlate> plates;
    for (std::size_t i = 0; i < built.size(); ++i) {
        REQUIRE(built[i].implant);
        plates.push_back({i + 1, builtinCatalog().find(planned[i].id), &*built[i].implant});
    }
    auto templates = buildTemplates(bone, plates, options);
    REQUIRE_MESSAGE(templates.ok(), templates.error());
    return std::move(*templates);
}

void checkPrintable(const TriMesh& shell)
{
    const ShellCheck check = checkShell(shell);
    CHECK(check.boundaryEdges == 0);
    CHECK(check.nonManifoldEdges == 0);
    CHECK(check.misorientedEdges == 0);
    CHECK(check.components == 1);
    CHECK(check.volume > 0.0);
    CHECK_FALSE(findSelfCrossing(shell, 1e-4f));
}

void checkRingsStandOffByTheirGap(const TriMesh& shell, const PlateGeometry& plate)
{
    REQUIRE(plate.implant);
    REQUIRE(plate.fit);
    const auto model = surfaceOf(shell);
    for (std::size_t i = 0; i < plate.implant->rings.size(); ++i) {
        CAPTURE(i);
        const ImplantRing& ring = plate.implant->rings[i];
        const auto hit = model->pick({ring.centre - 0.5f * ring.screwAxis, ring.screwAxis, 0.0f, 20.0f});
        REQUIRE(hit);
        CAPTURE(plate.fit->rings[i].gapMm);
        CHECK(std::abs((hit->distance - 0.5f) - plate.fit->rings[i].gapMm) <= 0.05f);
    }
}

} // namespace platefit::test
