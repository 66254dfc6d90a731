// From a planned plate to its geometry: snap the centre, trace the baseline,
// build the implant, check that it is a physical plate and measure its fit.
// The one path the CLI, the viewer and its worker all use.
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string>

#include "planning/catalog/catalog.h"
#include "planning/fit/plate_fit.h"
#include "planning/plan/plan.h"
#include "planning/plate/baseline.h"
#include "planning/plate/fracture.h"
#include "planning/plate/implant.h"
#include "planning/plate/plate_invariants.h"

namespace platefit {

// Arc length the baseline covers on each side: half the plate's length + 1 mm.
float baselineHalfLength(const PlateSpec& plate);

// The plate's baseline: its length, the planned accuracy, method, markers and
// shift, the catalog's largest span and the plate system's bend radius.
BaselineRequest baselineRequestFor(const Catalog& catalog, const PlateSpec& plate, const Placement& placement,
                                   const PlannedPlate& planned);

// Why a plan's arm markers cannot bend its shaped plates' arms
// ("plates[1].arm_markers: hole 3 is not an arm end of Y5 (its arm ends are
// holes 1, 4 and 5)"); empty when they can. A straight plate's arm markers,
// like a shaped plate's baseline markers, are ignored; a plate the catalog
// does not know is left to computePlate.
std::optional<std::string> armMarkersProblem(const Plan& plan, const Catalog& catalog);

// Wall-clock time of each step, ms (0 for a step that did not run).
struct PlateTimings {
    double snap = 0.0;
    double baseline = 0.0;
    double implant = 0.0;
    double invariants = 0.0; // checkPlateInvariants on the built implant
    double fit = 0.0;
};

// What to make of a planned plate.
struct PlateRequest {
    // The implant and its fit (the worker's job); false stops after the baseline
    // (what the UI thread does each frame).
    bool buildShell = false;
    // Slide the plate along its path (from where its planned shift put it) so
    // that the middle of the widest span under it lies at the plate's middle
    // (PlateSpec::middleOffset); PlateGeometry::shift is then the shift to plan.
    bool centreOnGap = false;
    // The plan's fracture lines, traced (traceFractures): a plate `across` one
    // has its holes counted on each side of it. Read only during the call.
    const std::vector<FractureLine>* fractures = nullptr;
    // With the shell, its fit too (an export of the shells alone needs none).
    bool measureFit = true;
    // The bone's fragments by triangle (fragmentNumbers): the fit counts the
    // plate's screws in each. Empty: the bone is one piece. Read only during the call.
    std::span<const std::uint32_t> fragmentOf = {};
};

struct PlateGeometry {
    Placement placement;
    Baseline baseline;
    std::optional<Implant> implant; // empty when not asked for or when it failed
    std::optional<Fit> fit;         // with the implant
    std::string problem;            // why the plate could not be built; empty when fine
    // Set when the builder made a plate that is not physical (the problem says
    // which invariant broke and where): a defect of the builder, not a refusal
    // for a reason of the bone such as the surface ending under it.
    std::optional<PlateInvariant> defect;
    std::string warning; // what was asked but could not be done: "no gap under the plate"
    float shift = 0.0f;  // arc length from the centre to the plate's centre along the path (the planned one,
                         // or the one centring on the gap found)
    PlateTimings timings;
};

PlateGeometry computePlate(const Surface& surface, const Catalog& catalog, const PlannedPlate& planned,
                           const PlateRequest& request);
// The same with only buildShell chosen.
PlateGeometry computePlate(const Surface& surface, const Catalog& catalog, const PlannedPlate& planned,
                           bool buildShell);

// The check every built plate passes before it is kept: a plate that breaks an
// invariant of a physical plate (plate_invariants.h) loses its implant and fit,
// so it is never shown, fitted, exported or reported; its problem says so
// ("M-4138 is not a physical plate (a defect of the builder, please report
// it): rings 2 and 3 are ...") and defect names the invariant. Timed as
// timings.invariants. Returns false when the plate was refused. computePlate
// runs it on every plate it builds, right after building it, with the ring
// elements the plate was built of (see checkPlateInvariants).
// A shaped plate's elements are its layoutElements.
bool keepIfPhysical(const PlateSpec& plate, PlateGeometry& geometry, const RingSet* elements = nullptr,
                    const std::vector<RingElement>* layoutElements = nullptr);

// The shift (arc length along the path from the centre to the plate's centre)
// that puts the middle of the widest span on the baseline at the plate's
// middle; empty when the baseline crosses no span.
std::optional<float> gapCentringShift(const PlateSpec& plate, const Baseline& baseline);

// The fit of a built plate, as computePlate measures it (for timing it alone);
// with a fracture line (and its index in the plan), its holes on each side,
// and with the bone's fragments by triangle, its screws in each.
Fit measurePlateFit(const Surface& surface, const Catalog& catalog, const PlateSpec& plate,
                    const Implant& implant, const Baseline& baseline, const FractureLine* fracture = nullptr,
                    int fractureIndex = 0, std::span<const std::uint32_t> fragmentOf = {});

} // namespace platefit
