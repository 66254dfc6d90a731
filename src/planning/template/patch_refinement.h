// Making a surface patch finer where it is to be cut along a small curve (a
// pilot hole's rim, 1.5 mm across, on bone whose triangles are often wider
// than that): its triangles there are split until no edge is longer than
// asked, and the patch stays one surface without T-junctions.
#pragma once

#include "planning/template/surface_patch.h"

namespace platefit {

// Splits every triangle that may reach a value at or below level (one whose
// lowest corner value, less its longest edge, is below level: valueAt grows
// at most 1 per mm) until its longest edge is at most maxEdge. Edges are
// split at their middles, each triangle always across its longest one
// (longest-edge bisection), and an edge split in one triangle is split in the
// triangle on its other side too. The new vertices lie on the old triangles,
// so the patch's shape does not change; each takes valueAt there and the
// normal of its edge's ends.
void refineNear(SurfacePatch& patch, const PatchValue& valueAt, float level, float maxEdge);

} // namespace platefit
