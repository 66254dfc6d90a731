// Where a mesh holds rigid copies of a part: runs of its triangles that are the
// part's triangles at shifted vertex indices, with the part's positions moved
// by one rotation and translation. What is known of the part (that it does not
// cross itself) is then known of each copy, without looking again.
#pragma once

#include <cstdint>
#include <vector>

#include "mesh/tri_mesh.h"

namespace platefit {

// Consecutive triangles of a mesh: [first, first + count).
struct TriangleRun {
    std::uint32_t first = 0;
    std::uint32_t count = 0;
};

// The runs of `mesh` that are rigid copies of one of `parts` (every triangle of
// the part, in its order, at vertex indices shifted by one offset, and every
// position of the part within `tolerance` mm of one rotation and translation
// of it), in mesh order. A mirror image is no copy. One pass over the mesh,
// which steps over each copy found.
std::vector<TriangleRun> findRigidCopies(const TriMesh& mesh, const std::vector<const TriMesh*>& parts,
                                         float tolerance);

} // namespace platefit
