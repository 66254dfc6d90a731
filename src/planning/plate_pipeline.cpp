// The one path from a planned plate to its geometry, shared by the CLI, the
// viewer and its worker: snap the centre, trace the baseline, build the shell.
#include "planning/plate_pipeline.h"

#include "geometry/stopwatch.h"

namespace platefit {

float baselineHalfLength(const PlateSpec& plate) { return 0.5f * plate.overallLength() + 1.0f; }

BaselineRequest baselineRequestFor(const PlateSpec& plate, const Placement& placement,
                                   const PlannedPlate& planned)
{
    BaselineRequest request;
    request.placement = placement;
    request.halfLength = baselineHalfLength(plate);
    request.accuracy = planned.accuracy;
    request.method = planned.method;
    request.markers = planned.markers;
    return request;
}

PlateGeometry computePlate(const Surface& surface, const Catalog& catalog, const PlannedPlate& planned,
                           bool buildShell)
{
    PlateGeometry geometry;
    const PlateSpec* plate = catalog.find(planned.article);
    if (!plate) {
        geometry.problem = "unknown plate '" + planned.article + "'";
        return geometry;
    }
    const Stopwatch snapClock;
    auto placement = placeOnSurface(surface, planned.center, planned.direction);
    geometry.timings.snap = snapClock.elapsedMs();
    if (!placement) {
        geometry.problem = placement.error();
        return geometry;
    }
    geometry.placement = *placement;
    const Stopwatch baselineClock;
    geometry.baseline = computeBaseline(surface, baselineRequestFor(*plate, geometry.placement, planned));
    geometry.timings.baseline = baselineClock.elapsedMs();
    if (!geometry.baseline.complete()) {
        geometry.problem = geometry.baseline.problem;
        return geometry;
    }
    if (!buildShell) {
        return geometry;
    }
    const Stopwatch implantClock;
    auto implant = buildImplant(*plate, catalog.rings(), geometry.baseline);
    geometry.timings.implant = implantClock.elapsedMs();
    if (!implant) {
        geometry.problem = implant.error();
        return geometry;
    }
    geometry.implant = std::move(*implant);
    return geometry;
}

} // namespace platefit
