// Whether a triangle mesh passes through itself: two of its triangles that
// share no vertex and cross each other. Touching, coplanar contact and float
// noise are not crossings; a part of the mesh through another is. A hierarchy
// of the triangles' boxes keeps it to the pairs that are near.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <vector>

#include "mesh/rigid_copies.h"
#include "mesh/tri_mesh.h"

namespace platefit {

using Triangle = std::array<glm::vec3, 3>;

// A point where triangles a and b cross: each passes through the other's plane
// by more than `tolerance` (mm) on both sides, and their stretches on the line
// where the planes meet overlap by more than it. Empty when they do not.
std::optional<glm::vec3> trianglesCross(const Triangle& a, const Triangle& b, float tolerance);

struct SelfCrossing {
    std::uint32_t first = 0; // triangle indices, first < second
    std::uint32_t second = 0;
    glm::vec3 point{0.0f}; // on both
};

// The first crossing of two triangles of `mesh` that share no vertex index, in
// the hierarchy's order (the same mesh gives the same answer); empty when
// there is none. Triangles with a position that is not finite are left out.
// Two triangles of one of the `known` runs are not tested: the caller knows
// they do not cross (a rigid copy of a part that does not cross itself).
std::optional<SelfCrossing> findSelfCrossing(const TriMesh& mesh, float tolerance,
                                             const std::vector<TriangleRun>& known = {});

} // namespace platefit
