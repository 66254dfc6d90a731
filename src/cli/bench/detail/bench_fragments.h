// The fragment rows of `platefit bench`, on a fragment of about 20 000
// triangles (the bone's triangles nearest a bench point, taken as a piece of
// their own): moving it (a new placement of the bone built in pieces, against
// the posed mesh and its whole BVH built again), the queries on the bone so
// moved, the mirror plane of the whole bone, and the alignment to the mirror
// of the fragment displaced 4 mm and 8 degrees, the mirror's BVH built included.
#pragma once

#include <vector>

#include "cli/bench/detail/bench_support.h"
#include "planning/bone/surface.h"
#include "planning/plate/baseline.h"

namespace platefit {

inline constexpr const char* moveRow = "fragment move (new transform, no BVH rebuild)";
inline constexpr const char* rebuildRow = "fragment move, posed mesh + whole BVH (as before)";
inline constexpr const char* piecesRow = "bone in 2 pieces, a BVH each (the first move)";
inline constexpr const char* meshCopyRow = "  the posed mesh's copy (part of a move)";
inline constexpr const char* mirrorPlaneRow = "mirror plane of the whole bone";
inline constexpr const char* alignMirrorRow = "align to mirror, fragment of 20k triangles";

// Fails when the bone cannot be built in pieces, or the plane or the alignment fails on it.
Status benchFragments(const Surface& surface, const std::vector<Placement>& placements, int runs,
                      Timings& timings);

} // namespace platefit
