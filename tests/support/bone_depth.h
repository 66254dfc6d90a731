// Whether and how deep a point lies inside the bone, measured without the code
// under test: the parity of the surface's crossings along a ray (from below an
// open sheet such as a plane, a slot or a groove a ray upward crosses it once),
// and the distance to the nearest surface point.
#pragma once

#include <limits>

#include "mesh/tri_mesh.h"
#include "planning/bone/surface.h"

namespace platefit::test {

// Nearly +Z, off the axes so a ray does not run along a grid's edges.
inline const glm::vec3 kParityDirection = glm::normalize(glm::vec3(0.0137f, 0.0291f, 1.0f));

// 0 outside the bone; inside, the distance to its surface (mm). The parity ray
// runs along `direction`.
float depthInside(const Surface& surface, const glm::vec3& point,
                  const glm::vec3& direction = kParityDirection);

// The deepest of the mesh's vertices inside the bone.
float deepestInside(const Surface& surface, const TriMesh& mesh);

// A mesh with a fracture gap cut across it: the triangles that reach within
// width / 2 of the plane through `point` with unit normal `normal` removed, so
// the gap is at least `width` wide; halfGap is how far from the plane the
// removed triangles reach. Only triangles within `reach` of `point` are
// removed (a gap across the chin, with the bone behind it kept). The result is
// open: a parity ray must stay out of the gap (run parallel to the plane from
// a point outside it).
struct CutMesh {
    TriMesh mesh;
    float halfGap = 0.0f;
};
CutMesh withoutSlab(const TriMesh& mesh, const glm::vec3& point, const glm::vec3& normal, float width,
                    float reach = std::numeric_limits<float>::infinity());

} // namespace platefit::test
