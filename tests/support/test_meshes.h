// Small meshes with known answers, built in code for the tests.
#pragma once

#include "mesh/tri_mesh.h"

namespace platefit::test {

// An axis-aligned box from lo to hi, 12 triangles, outward oriented.
TriMesh boxMesh(glm::vec3 lo, glm::vec3 hi);

// Both meshes as one, b's vertices after a's (two pieces, unless they share
// vertices), with vertex normals.
TriMesh joinedMesh(const TriMesh& a, const TriMesh& b);

// count separate triangles with awkward coordinates (tiny, huge, many digits)
// for exact round trips; the same ones every time.
TriMesh randomSoup(std::size_t count);

// How many of the mesh's normals are farther than 1e-5 from the expected one:
// the normalized sum of the vertex's triangles' area vectors, summed here in
// double (+Z for a vertex of no triangle of any area). Fails when the mesh has
// not one normal per position.
std::size_t normalsNotAreaWeighted(const TriMesh& mesh);

// The length of the shortest area vector of a triangle (in float, as the
// mesh's positions give it).
float smallestDoubleArea(const TriMesh& mesh);

} // namespace platefit::test
