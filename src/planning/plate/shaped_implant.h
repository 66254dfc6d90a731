// The builder of shaped plates (L, T, Y, X, double-Y, curved): the flat
// layout laid onto the bone run by run from the vertex nearest its centre,
// each run walked over the bone in its layout direction, turned from the ring
// it leaves in that ring's plane (so the angles between arms at a junction
// are the layout's) and laid as a straight plate's chain is: rigid rings
// resting on the bone, bars bent clear of it within the system's limits. The
// rings are the catalog's layout elements, one per vertex, with a port per
// bar; the result is one closed shell, like a straight plate's.
#pragma once

#include <vector>

#include "core/expected.h"
#include "planning/bone/surface.h"
#include "planning/catalog/catalog.h"
#include "planning/plate/baseline.h"
#include "planning/plate/implant.h"

namespace platefit {

struct ShapedRequest {
    Placement placement;   // the plate's centre on the bone, its normal and its +x axis there
    float accuracy = 1.0f; // of the runs' paths, mm
    float maxSpan = 0.0f;  // the widest gap a run's path crosses, mm
};

// `elements` are Catalog::layoutElements(plate). Fails with the reason when a
// run's path cannot be traced (the surface ends under an arm).
Expected<Implant> buildShapedImplant(const PlateSpec& plate, const std::vector<RingElement>& elements,
                                     const Surface& surface, const ShapedRequest& request);

} // namespace platefit
