// A bone's fragments: its connected pieces. A displaced fracture in a CT or an
// STL usually comes as separate pieces; each is a fragment the surgeon may
// move back into place. Pieces connect through shared vertices (a welded mesh,
// as every loaded bone is), so a piece touching another at one corner is one
// fragment with it.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "mesh/tri_mesh.h"

namespace platefit {

struct Fragment {
    std::vector<std::uint32_t> triangles; // into the bone's mesh, ascending
    double area = 0.0;                    // mm^2
    double volume = 0.0;                  // signed, mm^3 (a closed piece's; an open one's is not meaningful)
    glm::dvec3 centre{0.0};               // of its surface (triangle centroids weighted by area)
    Box box = Box::none();                // of its triangles' corners
};

// The connected pieces of mesh, the largest (most triangles) first, pieces of
// the same size in the order of their first triangle: the same mesh always
// numbers its fragments the same way, as plans name them by number.
std::vector<Fragment> findFragments(const TriMesh& mesh);

// The centre of the fragments' surface together (area-weighted), the centre of
// the mesh they are all the pieces of.
glm::dvec3 surfaceCentre(const std::vector<Fragment>& fragments);

// The fragment's triangles as a mesh of their own (positions compacted, normals
// carried when the mesh has them).
TriMesh fragmentMesh(const TriMesh& mesh, const Fragment& fragment);

// The index of the fragment holding a triangle of the mesh (fragments as
// findFragments gives them for it), -1 when none does.
int fragmentOfTriangle(const std::vector<Fragment>& fragments, std::uint32_t triangle);

// Each of the mesh's triangleCount triangles' fragment number (from 1, as
// plans number them; 0 for one in none), or nothing when there are fewer than
// two fragments: what a plate's fit counts its screws in each fragment by.
std::vector<std::uint32_t> fragmentNumbers(const std::vector<Fragment>& fragments, std::size_t triangleCount);

} // namespace platefit
