// The one path from a planned plate to its geometry, shared by the CLI, the
// viewer and its worker: snap the centre, trace the baseline (slid along it to
// centre a gap when asked), build the shell, check that it is a physical plate
// and measure its fit.
#include "planning/pipeline/plate_pipeline.h"

#include <algorithm>

#include "core/stopwatch.h"
#include "planning/plate/plate_centreline.h"
#include "planning/plate/plate_path.h"
#include "planning/plate/shaped_implant.h"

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

// Where the fracture line crosses the baseline: the arc length between the
// two samples it passes between, if it does.
std::optional<float> crossingOf(const FractureLine* line, const Baseline& baseline)
{
    if (!line || !line->hasDirection()) {
        return std::nullopt;
    }
    int before = 0;
    for (std::size_t k = 0; k < baseline.samples.size(); ++k) {
        const BaselineSample& sample = baseline.samples[k];
        const std::optional<LinePoint> nearest = nearestOnLine(*line, sample.p);
        const int side = nearest ? offsetFromLine(*nearest, sample.p).side : 0;
        if (side != 0 && before != 0 && side != before) {
            return 0.5f * (sample.s + baseline.samples[k - 1].s);
        }
        before = side != 0 ? side : before;
    }
    return std::nullopt;
}

// A shaped plate: its axis traced through the centre for the view, its
// layout laid on the worker.
void computeShaped(const Surface& surface, const Catalog& catalog, const PlateSpec& plate,
                   const PlannedPlate& planned, const PlateRequest& request, PlateGeometry& geometry)
{
    const Stopwatch baselineClock;
    BaselineRequest axis = baselineRequestFor(catalog, plate, geometry.placement, planned);
    float along = 0.0f;
    for (const glm::vec2& hole : plate.layout.holes) {
        along = std::max(along, std::abs(hole.x));
    }
    axis.halfLength = along + 0.5f * plate.ringOuterDiameter + 1.0f;
    axis.markers.clear();
    axis.shift = 0.0f;
    geometry.baseline = computeBaseline(surface, axis);
    geometry.timings.baseline = baselineClock.elapsedMs();
    if (!request.buildShell) {
        return;
    }
    const std::vector<RingElement>* elements = catalog.layoutElements(plate);
    if (planned.offsetMm > 0.0f) {
        // A shaped plate's arms are one bar of 1 mm from a junction: too
        // short to arch off the bone and back onto it.
        geometry.problem = "the compression bend is for straight plates: " + plate.id + " is a shaped plate";
        return;
    }
    if (!elements) {
        geometry.problem = "cannot build " + plate.id + ": the catalog has no ring elements for its layout";
        return;
    }
    const Stopwatch implantClock;
    const ShapedRequest shaped{geometry.placement, planned.accuracy, catalog.path().maxSpan,
                               planned.armMarkers};
    auto implant = buildShapedImplant(plate, *elements, surface, shaped);
    geometry.timings.implant = implantClock.elapsedMs();
    if (!implant) {
        geometry.problem = implant.error();
        return;
    }
    geometry.implant = std::move(*implant);
    if (!keepIfPhysical(plate, geometry, nullptr, elements) || !request.measureFit) {
        return;
    }
    const FractureLine* fracture = crossedLine(planned, request, geometry.warning);
    const Stopwatch fitClock;
    geometry.fit = measurePlateFit(surface, catalog, plate, *geometry.implant, geometry.baseline, fracture,
                                   planned.across.value_or(0), request.fragmentOf);
    geometry.timings.fit = fitClock.elapsedMs();
}

} // namespace

std::optional<std::string> armMarkersProblem(const Plan& plan, const Catalog& catalog)
{
    for (std::size_t i = 0; i < plan.plates.size(); ++i) {
        const PlateSpec* plate = catalog.find(plan.plates[i].id);
        if (plate == nullptr || plate->straight()) {
            continue;
        }
        if (const std::optional<std::string> problem = armMarkerProblem(*plate, plan.plates[i].armMarkers)) {
            return "plates[" + std::to_string(i) + "].arm_markers: " + *problem;
        }
    }
    return std::nullopt;
}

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
                    int fractureIndex, std::span<const std::uint32_t> fragmentOf)
{
    return measureFit({surface, plate, catalog.fit(), implant, baseline, fracture, fractureIndex, fragmentOf});
}

bool keepIfPhysical(const PlateSpec& plate, PlateGeometry& geometry, const RingSet* elements,
                    const std::vector<RingElement>* layoutElements)
{
    if (!geometry.implant) {
        return true;
    }
    const Stopwatch clock;
    const std::optional<InvariantBreak> broken =
        checkPlateInvariants(plate, *geometry.implant, elements, layoutElements);
    geometry.timings.invariants = clock.elapsedMs();
    if (!broken) {
        return true;
    }
    geometry.problem =
        plate.id + " is not a physical plate (a defect of the builder, please report it): " + broken->message;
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
    if (!plate->straight()) {
        computeShaped(surface, catalog, *plate, planned, request, geometry);
        return geometry;
    }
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
    std::string warning;
    const FractureLine* fracture = crossedLine(planned, request, warning);
    const Stopwatch implantClock;
    const CompressionBend bend{planned.offsetMm, crossingOf(fracture, geometry.baseline)};
    auto implant = buildImplant(*plate, catalog.rings(), geometry.baseline, surface, bend);
    geometry.timings.implant = implantClock.elapsedMs();
    if (!implant) {
        geometry.problem = implant.error();
        return geometry;
    }
    geometry.implant = std::move(*implant);
    if (!keepIfPhysical(*plate, geometry, &catalog.rings()) || !request.measureFit) {
        return geometry;
    }
    geometry.warning += (geometry.warning.empty() || warning.empty() ? "" : "; ") + warning;
    const Stopwatch fitClock;
    geometry.fit = measurePlateFit(surface, catalog, *plate, *geometry.implant, geometry.baseline, fracture,
                                   planned.across.value_or(0), request.fragmentOf);
    geometry.timings.fit = fitClock.elapsedMs();
    return geometry;
}

PlateGeometry computePlate(const Surface& surface, const Catalog& catalog, const PlannedPlate& planned,
                           bool buildShell)
{
    return computePlate(surface, catalog, planned, PlateRequest{buildShell, false});
}

} // namespace platefit
