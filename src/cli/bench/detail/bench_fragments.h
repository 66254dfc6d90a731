// The fragment rows of `platefit bench`: the mirror plane of the whole bone,
// and the alignment to the mirror of a fragment of about 20 000 triangles (the
// bone's triangles nearest a bench point, taken as a piece of their own and
// displaced 4 mm and 8 degrees), the mirror's BVH built included.
#pragma once

#include <vector>

#include "cli/bench/detail/bench_support.h"
#include "planning/bone/surface.h"
#include "planning/plate/baseline.h"

namespace platefit {

inline constexpr const char* mirrorPlaneRow = "mirror plane of the whole bone";
inline constexpr const char* alignMirrorRow = "align to mirror, fragment of 20k triangles";

// Fails when the plane or the alignment fails on this bone.
Status benchFragments(const Surface& surface, const std::vector<Placement>& placements, int runs,
                      Timings& timings);

} // namespace platefit
