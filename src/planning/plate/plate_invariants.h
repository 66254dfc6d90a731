// The invariants of a physical plate, in one place: what every built plate must
// be before it is shown, fitted, exported or reported. A plate that breaks one
// is a defect of the builder, never a property of the bone: where the bone is
// sharper than the plate can follow, the plate stands off it (a gap the fit
// measures), it does not fold, stretch or reach out.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "planning/catalog/catalog.h"
#include "planning/plate/implant.h"

namespace platefit {

// How far the ring centres' distance may stray from the pitch: the underside of
// a bent bar is shorter over a convex bend and longer over a concave one, and
// the chord between two centres is shorter than the arc.
inline constexpr float kPitchShorterBy = 0.75f; // mm
inline constexpr float kPitchLongerBy = 0.35f;  // mm
// No vertex of the shell lies farther from the plate's middle than half its
// overall length plus this (the ring's half-width and the bends' rise).
inline constexpr float kReachBeyondHalfLength = 3.5f; // mm

enum class PlateInvariant {
    ClosedShell,        // one closed, outward-oriented 2-manifold shell
    NoSelfIntersection, // no two triangles that share no vertex intersect
    Pitch,              // consecutive ring centres a pitch apart (within the bounds above)
    Reach,              // nothing farther from the middle than half the length + kReachBeyondHalfLength
    BarBend,            // no bar's centreline bent tighter than the system's minimum radius
    BarLength,          // every bar of the catalog's length (pitch - ring outer diameter, same bounds)
};

// "one closed shell", "no self-intersection", "pitch", "reach", "bar bend", "bar length".
const char* invariantName(PlateInvariant invariant);

struct InvariantBreak {
    PlateInvariant invariant = PlateInvariant::ClosedShell;
    // Which and where, in words a developer can act on: "rings 2 and 3 are
    // 16.0 mm apart, the pitch is 6.0 mm (5.25 to 6.35 allowed)".
    std::string message;
};

// Checks every invariant of `implant` as built for `plate`: the first one
// broken (in the order of PlateInvariant), or none. Given the ring elements the
// plate is built of, a ring that is a rigid copy of its element, vertex for
// vertex, is not tested against itself for crossings (an element does not
// cross itself: rings_test checks each), only against the rest of the shell:
// several times quicker. Without them every pair of triangles is tested.
// A shaped plate's elements are its layoutElements (Catalog::layoutElements).
std::optional<InvariantBreak> checkPlateInvariants(const PlateSpec& plate, const Implant& implant,
                                                   const RingSet* elements = nullptr,
                                                   const std::vector<RingElement>* layoutElements = nullptr);

} // namespace platefit
