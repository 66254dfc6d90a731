// Shared steps of the plate tests: the built-in catalog, and a planned plate
// built through the pipeline with what every built plate must be (one closed
// outward shell, nothing of it inside the bone by ray parity, a fit).
#pragma once

#include "planning/pipeline/plate_pipeline.h"

namespace platefit::test {

const Catalog& builtinCatalog();

// Builds the plate (shell and fit, with the plan's fracture lines when given)
// and checks it; fails the test when it cannot be built.
PlateGeometry buildAndCheck(const Surface& surface, const PlannedPlate& planned, bool centreOnGap = false,
                            const std::vector<FractureLine>* fractures = nullptr);

} // namespace platefit::test
