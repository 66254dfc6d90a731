// Where the benchmark places plates: a fixed set of surface points found the
// same way every run, each with room for the longest plate of the catalog.
#pragma once

#include <cstddef>
#include <vector>

#include "planning/bone/surface.h"
#include "planning/catalog/catalog.h"
#include "planning/plate/baseline.h"

namespace platefit {

// Rays from outside the bounding box toward its centre, along the 26 directions
// of the faces, edges and corners of a cube; the first hit is kept when a walk
// baseline for the longest plate (angle 0) completes there. At most maxPoints.
std::vector<Placement> benchPlacements(const Surface& surface, const Catalog& catalog, std::size_t maxPoints);

// The catalog's straight plate with the largest overall length (a shaped one
// only when it has no straight plate).
const PlateSpec& longestPlate(const Catalog& catalog);

} // namespace platefit
