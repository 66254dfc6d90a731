// Bones made for the fragment tests: a shape symmetric on purpose about a known
// plane, and a fragment cut free of a mesh by a gap.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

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

// Where the fragment tests put the blob: its plane of symmetry tilted by 5
// degrees and shifted 3 mm along its normal.
RigidMotion blobPlacement();

// The placed blob with a piece of its +x side cut free by a 2 mm gap about
// `site`, and the same with that piece (fragment 2) moved 4 mm and turned 8
// degrees about its centre.
struct DisplacedBlob {
    TriMesh home;
    TriMesh displaced;
    glm::vec3 site{0.0f};
    std::vector<std::uint32_t> piece; // the cut piece's triangles (the same in both)
};
DisplacedBlob displacedBlob();

// skull_yahoo.stl with a piece of its right cheek (the patient's right is -x,
// the face toward -y) cut free: 14 mm about the point a ray from the front and
// side meets first, by a 2 mm gap. None when the skull is absent (the test
// skips); a skull that cannot be read or cut throws.
struct CheekCut {
    TriMesh cut;
    glm::vec3 cheek{0.0f};   // the point the ray met
    glm::vec3 eyeward{0.0f}; // unit, from the cheek back toward where the ray came from
};
std::optional<CheekCut> skullCheekCut();

// How far the corners of `triangles` in mesh, moved by `moved`, lie from the
// same corners in home, mm rms: the meshes hold the same triangles in the same
// order (as a mesh posed from home, or its STL read back, does).
double rmsFromHome(const TriMesh& home, const TriMesh& mesh, const std::vector<std::uint32_t>& triangles,
                   const RigidMotion& moved = {});

// A closed bar 40 mm long (x from -20 to 20), 10 wide (y from -5 to 5) and 6
// high (z from 0 to 6), its faces split into small triangles: a bone of one
// piece for the tests that split it along a line.
TriMesh splittableBar();

} // namespace platefit::test
