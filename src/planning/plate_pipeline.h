// From a planned plate to its geometry: snap the centre, trace the baseline,
// build the implant. The one path the CLI, the viewer and its worker all use.
#pragma once

#include <optional>
#include <string>

#include "planning/baseline.h"
#include "planning/catalog.h"
#include "planning/implant.h"
#include "planning/plan.h"

namespace platefit {

// Arc length the baseline covers on each side: half the plate's length + 1 mm.
float baselineHalfLength(const PlateSpec& plate);

BaselineRequest baselineRequestFor(const PlateSpec& plate, const Placement& placement,
                                   const PlannedPlate& planned);

// Wall-clock time of each step, ms (0 for a step that did not run).
struct PlateTimings {
    double snap = 0.0;
    double baseline = 0.0;
    double implant = 0.0;
};

struct PlateGeometry {
    Placement placement;
    Baseline baseline;
    std::optional<Implant> implant; // empty when not asked for or when it failed
    std::string problem;            // why the plate could not be built; empty when fine
    PlateTimings timings;
};

// buildShell = false stops after the baseline (what the UI thread does each frame).
PlateGeometry computePlate(const Surface& surface, const Catalog& catalog, const PlannedPlate& planned,
                           bool buildShell);

} // namespace platefit
