// The builder of shaped plates (L, T, Y, X, double-Y, curved): the flat
// layout laid onto the bone run by run from the vertex nearest its centre,
// each run walked over the bone in its layout direction, turned from the ring
// it leaves in that ring's plane (so the angles between arms at a junction
// are the layout's) and laid as a straight plate's chain is: rigid rings
// resting on the bone, bars bent clear of it within the system's limits. The
// rings are the catalog's layout elements, one per vertex, with a port per
// bar; the result is one closed shell, like a straight plate's.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "core/expected.h"
#include "planning/bone/surface.h"
#include "planning/catalog/catalog.h"
#include "planning/plate/baseline.h"
#include "planning/plate/implant.h"

namespace platefit {

// An arm's end hole dragged over the bone: the run of bars that ends at `hole`
// (an arm end, see armEndHoles) is traced from the ring it leaves through
// `position` (a point on the bone), so the arm bends in the plate's plane as
// far as its bars allow.
struct ArmMarker {
    int hole = 0; // 0-based (the plan and the report number holes from 1)
    glm::vec3 position{0.0f};

    bool operator==(const ArmMarker&) const = default;
};

struct ShapedRequest {
    Placement placement;   // the plate's centre on the bone, its normal and its +x axis there
    float accuracy = 1.0f; // of the runs' paths, mm
    float maxSpan = 0.0f;  // the widest gap a run's path crosses, mm
    std::vector<ArmMarker> armMarkers;
};

// The holes an arm ends at, ascending: each hole of one bar that a run of
// the layout ends at (not the root, which no run ends at).
std::vector<int> armEndHoles(const PlateLayout& layout);

// Why `markers` cannot bend the arms of `plate` ("hole 3 is not an arm end of
// Y5 (its arm ends are holes 1, 4 and 5)", holes numbered from 1); empty when
// each names an arm end, at most one per hole.
std::optional<std::string> armMarkerProblem(const PlateSpec& plate, const std::vector<ArmMarker>& markers);

// `elements` are Catalog::layoutElements(plate). Fails with the reason when a
// run's path cannot be traced (the surface ends under an arm).
Expected<Implant> buildShapedImplant(const PlateSpec& plate, const std::vector<RingElement>& elements,
                                     const Surface& surface, const ShapedRequest& request);

} // namespace platefit
