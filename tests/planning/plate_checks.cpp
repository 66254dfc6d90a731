// Shared steps of the plate tests (see plate_checks.h).
#include "planning/plate_checks.h"

#include <doctest/doctest.h>

#include "mesh/mesh_topology.h"
#include "support/bone_depth.h"

namespace platefit::test {

const Catalog& builtinCatalog()
{
    // Read once for all tests: the catalog is immutable.
    static const Catalog catalog = Catalog::builtin().value();
    return catalog;
}

PlateGeometry buildAndCheck(const Surface& surface, const PlannedPlate& planned, bool centreOnGap,
                            const std::vector<FractureLine>* fractures)
{
    PlateGeometry geometry =
        computePlate(surface, builtinCatalog(), planned, PlateRequest{true, centreOnGap, fractures});
    REQUIRE_MESSAGE(geometry.problem.empty(), geometry.problem);
    REQUIRE(geometry.implant);
    REQUIRE(geometry.fit);
    CHECK(checkShell(geometry.implant->shell).closedOutward());
    CHECK(deepestInside(surface, geometry.implant->shell) <= 0.05f);
    return geometry;
}

} // namespace platefit::test
