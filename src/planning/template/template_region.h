// Where on the bone a template lies: each plate's region (the bone within a
// margin of its footprint, in one piece with the bone under its rings, so a
// far sheet of bone within the margin, such as the other side of a thin wall,
// is not taken), the plates whose regions touch grouped into one template,
// and a group's region as a patch to cut.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "planning/bone/surface.h"
#include "planning/template/plate_footprint.h"
#include "planning/template/surface_patch.h"

namespace platefit {

// The bone triangles (indices into bone.mesh()) with a corner within margin
// of the footprint, connected through shared edges to those under its discs'
// centres; ascending.
std::vector<std::uint32_t> plateRegion(const Surface& bone, const PlateFootprint& footprint, float margin);

// The plates (indices into regions) whose regions share a bone vertex, by
// union-find over all pairs that do: each group ascending, the groups by their
// first plate.
std::vector<std::vector<std::size_t>>
groupTouchingRegions(const TriMesh& bone, const std::vector<std::vector<std::uint32_t>>& regions);

// The union of the regions' triangles as a patch of their own vertices, each
// valued by its distance to the nearest of the footprints.
SurfacePatch regionPatch(const TriMesh& bone, const std::vector<const std::vector<std::uint32_t>*>& regions,
                         const std::vector<const PlateFootprint*>& footprints);

// The distance from p to the nearest of the footprints.
float footprintsDistance(const std::vector<const PlateFootprint*>& footprints, const glm::vec3& p);

} // namespace platefit
