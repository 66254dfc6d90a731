// The one path from a planned plate to its geometry, shared by the CLI, the
// viewer and its worker: snap the centre, trace the baseline (slid along it to
// centre a gap when asked), build the shell, check that it is a physical plate
// and measure its fit.
#include "planning/pipeline/plate_pipeline.h"

#include <algorithm>

#include "core/stopwatch.h"
#include "planning/plate/plate_centreline.h"
#include "planning/plate/plate_path.h"

namespace platefit {

namespace {

// The line the plate crosses among the request's; a line it names that is not
// there is a warning (its screws go uncounted).
const FractureLine* crossedLine(const PlannedPlate& planned, const PlateRequest& request,
                                std::string& warning)
{
    if (!planned.across) {
        return nullptr;
    }
    const int index = *planned.across;
    if (request.fractures && index >= 0 && std::size_t(index) < request.fractures->size()) {
        return &(*request.fractures)[std::size_t(index)];
    }
    warning += (warning.empty() ? "" : "; ") + std::string("fracture ") + std::to_string(index + 1) +
               " is not among the plan's lines: the screws on each side of it are not counted";
    return nullptr;
}

} // namespace

float baselineHalfLength(const PlateSpec& plate) { return 0.5f * plate.overallLength() + 1.0f; }

BaselineRequest baselineRequestFor(const Catalog& catalog, const PlateSpec& plate, const Placement& placement,
                                   const PlannedPlate& planned)
{
    BaselineRequest request;
    request.placement = placement;
    request.halfLength = baselineHalfLength(plate);
    request.accuracy = planned.accuracy;
    request.method = planned.method;
    request.markers = planned.markers;
    request.shift = planned.shift;
    request.maxSpan = catalog.path().maxSpan;
    request.closingRadius = plate.system.minBendRadius;
    request.closingHalfWidth = 0.5f * plate.ringOuterDiameter;
    return request;
}

std::optional<float> gapCentringShift(const PlateSpec& plate, const Baseline& baseline)
{
    if (baseline.spans.empty() || baseline.centreline.size() < 2) {
        return std::nullopt;
    }
    const Span widest = *std::max_element(baseline.spans.begin(), baseline.spans.end(),
                                          [](const Span& a, const Span& b) { return a.width() < b.width(); });
    // The plate's centre lies middleOffset before its middle, along the centreline.
    const float centre = sigmaOfS(baseline.centreline, widest.middle()) - plate.middleOffset();
    return sOfSigma(baseline.centreline, centre);
}

Fit measurePlateFit(const Surface& surface, const Catalog& catalog, const PlateSpec& plate,
                    const Implant& implant, const Baseline& baseline, const FractureLine* fracture,
                    int fractureIndex)
{
    return measureFit({surface, plate, catalog.fit(), implant, baseline, fracture, fractureIndex});
}

bool keepIfPhysical(const PlateSpec& plate, PlateGeometry& geometry, const RingSet* elements)
{
    if (!geometry.implant) {
        return true;
    }
    const Stopwatch clock;
    const std::optional<InvariantBreak> broken = checkPlateInvariants(plate, *geometry.implant, elements);
    geometry.timings.invariants = clock.elapsedMs();
    if (!broken) {
        return true;
    }
    geometry.problem =
        plate.id +
        " is not a physical plate (a defect of the builder, please report it): " + broken->message;
    geometry.defect = broken->invariant;
    geometry.implant.reset();
    geometry.fit.reset();
    return false;
}

PlateGeometry computePlate(const Surface& surface, const Catalog& catalog, const PlannedPlate& planned,
                           const PlateRequest& request)
{
    PlateGeometry geometry;
    const PlateSpec* plate = catalog.find(planned.id);
    if (!plate) {
        geometry.problem = "unknown plate '" + planned.id + "'";
        return geometry;
    }
    const Stopwatch snapClock;
    // A centre in a gap stays in it, at the level of the bone around (as far as the viewer and place look).
    auto placement =
        placeOnSurface(surface, planned.centre, planned.direction, 0.5f * catalog.path().maxSpan);
    geometry.timings.snap = snapClock.elapsedMs();
    if (!placement) {
        geometry.problem = placement.error();
        return geometry;
    }
    geometry.placement = *placement;
    const Stopwatch baselineClock;
    BaselineRequest baselineRequest = baselineRequestFor(catalog, *plate, geometry.placement, planned);
    geometry.baseline = computeBaseline(surface, baselineRequest);
    geometry.shift = baselineRequest.shift;
    if (request.centreOnGap && geometry.baseline.complete()) {
        if (const std::optional<float> shift = gapCentringShift(*plate, geometry.baseline)) {
            baselineRequest.shift = *shift;
            geometry.shift = *shift;
            geometry.baseline = computeBaseline(surface, baselineRequest);
        } else {
            geometry.warning = "no gap under the plate";
        }
    }
    geometry.timings.baseline = baselineClock.elapsedMs();
    if (!geometry.baseline.complete()) {
        geometry.problem = geometry.baseline.problem;
        return geometry;
    }
    if (!request.buildShell) {
        return geometry;
    }
    const Stopwatch implantClock;
    auto implant = buildImplant(*plate, catalog.rings(), geometry.baseline, surface);
    geometry.timings.implant = implantClock.elapsedMs();
    if (!implant) {
        geometry.problem = implant.error();
        return geometry;
    }
    geometry.implant = std::move(*implant);
    if (!keepIfPhysical(*plate, geometry, &catalog.rings()) || !request.measureFit) {
        return geometry;
    }
    const FractureLine* fracture = crossedLine(planned, request, geometry.warning);
    const Stopwatch fitClock;
    geometry.fit = measurePlateFit(surface, catalog, *plate, *geometry.implant, geometry.baseline, fracture,
                                   planned.across.value_or(0));
    geometry.timings.fit = fitClock.elapsedMs();
    return geometry;
}

PlateGeometry computePlate(const Surface& surface, const Catalog& catalog, const PlannedPlate& planned,
                           bool buildShell)
{
    return computePlate(surface, catalog, planned, PlateRequest{buildShell, false});
}

} // namespace platefit
