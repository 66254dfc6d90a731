// Bones made for the fragment tests: a shape symmetric on purpose about a known
// plane, and a fragment cut free of a mesh by a gap.
#pragma once

#include <glm/glm.hpp>

#include "mesh/tri_mesh.h"
#include "planning/fragments/rigid_motion.h"

namespace platefit::test {

// A lumpy closed blob about 80 mm across, the same on both sides of the plane
// x = 0 and like itself about no other plane, then turned and shifted by
// `placed`: its plane of symmetry goes through placed.translation with normal
// placed.rotation * (1, 0, 0).
TriMesh symmetricBlobMesh(const RigidMotion& placed, int subdivisions = 5);

// The mesh with the triangles that reach within gap / 2 of the sphere of
// `radius` about `centre` removed, so the bone inside the sphere is a piece of
// its own, `gap` or more from the rest (a fragment cut free).
TriMesh cutFree(const TriMesh& mesh, const glm::vec3& centre, float radius, float gap);

} // namespace platefit::test
