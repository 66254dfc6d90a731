// Midpoint subdivision: every triangle split into four, for measuring how the
// planning code scales with the size of the bone surface.
#pragma once

#include "mesh/tri_mesh.h"

namespace platefit {

// Splits every triangle into four at its edge midpoints, `times` times. Midpoints
// are shared between the two triangles of an edge, so a closed mesh stays closed
// and the surface (and its area) is unchanged. Normals are cleared.
TriMesh subdivideMidpoint(const TriMesh& mesh, int times);

} // namespace platefit
