// A bending template: a printable model of the bone under a plan's plates,
// not of the whole skull, to bend a stock plate on by hand. Its top is the
// bone within a margin of the plates' footprints (cut along that margin), its
// seat a raised rim around each plate's outline, and it is closed by walls
// down to a flat base, its normal chosen so that the top is a height field
// over it (base_direction.h). Plates whose regions touch
// share one template, unless the bone under them all cannot stand on one
// flat base in one piece: then each has its own. With pilot holes, a hole along each screw's axis runs
// through it from top to base.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "core/expected.h"
#include "core/progress.h"
#include "planning/bone/surface.h"
#include "planning/catalog/catalog.h"
#include "planning/plate/implant.h"
#include "planning/template/template_solid.h"

namespace platefit {

// The seat: a rim of this height around each plate's footprint, this wide,
// its sides sloping over the ramp (so no face of the rim is vertical). Its
// foot is this far off the footprint's outline, so that the top is cut there
// and the bone under the plate keeps its place.
inline constexpr float kSeatRimHeightMm = 0.4f;
inline constexpr float kSeatRimWidthMm = 0.6f;
inline constexpr float kSeatRimRampMm = 0.1f;
inline constexpr float kSeatRimFootMm = 0.02f;

struct TemplateOptions {
    float marginMm = 6.0f;   // the bone within this of a plate's footprint (limits::kTemplateMarginMm)
    float baseMm = 3.0f;     // the base this far below the top's lowest point (limits::kTemplateBaseMm)
    bool pilotHoles = false; // a pilot hole along each screw's axis (pilot_hole.h)
};

// A built plate of the plan, by its number in the plan (from 1).
struct TemplatePlate {
    std::size_t number = 0;
    const PlateSpec* plate = nullptr;
    const Implant* implant = nullptr;
};

struct BendingTemplate {
    std::vector<std::size_t> plates; // the numbers of the plates it holds, ascending
    TemplateSolid solid;             // one closed, outward-oriented shell that does not cross itself
    std::size_t piecesDropped = 0;   // pieces of bone cut off the region's largest by the margin
    double areaTrimmedMm2 = 0.0;     // bone of the region left out for turning too far from the base
    float steepestDeg = 0.0f;        // the top's bone turns at most this far from the base's normal
    // Plates whose regions touch this template's plate but which were made
    // apart, each from its own region (their templates overlap): the bone
    // under them all would fall in pieces on any one flat base. Ascending.
    std::vector<std::size_t> apartFrom;
    bool labelCrossedSolid = false; // unlabelled because its label, either way laid, crossed the solid
};

// Every template of the plates, in the order of their first plate. Fails, naming
// the template's plates, when one cannot be closed into a solid, is not one
// closed shell that does not cross itself (a defect, never written), or is a
// single plate's whose bone would fall in pieces on one flat base.
Expected<std::vector<BendingTemplate>> buildTemplates(const Surface& bone,
                                                      const std::vector<TemplatePlate>& plates,
                                                      const TemplateOptions& options,
                                                      Progress* progress = nullptr);

// "plate 2" or "plates 1, 2", for messages.
std::string platesNamed(const std::vector<std::size_t>& numbers);

// The height of the seat's rim at a distance from a plate's footprint.
float seatRimHeight(float distanceMm);

} // namespace platefit
