// Small meshes with known answers, built in code for the tests.
#pragma once

#include "geometry/tri_mesh.h"

namespace platefit::test {

// An axis-aligned box from lo to hi, 12 triangles, outward oriented.
TriMesh boxMesh(glm::vec3 lo, glm::vec3 hi);

} // namespace platefit::test
