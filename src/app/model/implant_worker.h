// The implant worker: the viewer's plates built in the background on a
// RevisionWorker, one job per plate (keyed by its id, tagged by its revision).
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "app/model/revision_worker.h"
#include "planning/bone/surface.h"
#include "planning/catalog/catalog.h"
#include "planning/pipeline/plate_pipeline.h"

namespace platefit {

// A plate to build: the inputs copied (the surface and catalog are shared read-only).
struct PlateJob {
    std::shared_ptr<const Surface> surface;
    std::shared_ptr<const Catalog> catalog;
    PlannedPlate plate;
    // The plan's lines traced on the bone: a plate across one counts its holes
    // on each side of it.
    std::shared_ptr<const std::vector<FractureLine>> fractures;
    // The bone's fragment by triangle (fragmentNumbers; empty for one piece):
    // the fit counts the plate's screws in each.
    std::shared_ptr<const std::vector<std::uint32_t>> fragmentOf;
};

PlateGeometry buildPlateJob(const PlateJob& job);

using ImplantWorker = RevisionWorker<PlateJob, PlateGeometry>;

} // namespace platefit
