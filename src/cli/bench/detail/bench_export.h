// The export rows of `platefit bench`: the whole `platefit export` of a plan
// with one plate and of one with 1000 (loading the bone, building and writing
// every plate), so their ratio says what a plate costs beyond the fixed work;
// and the 1000 plates' shells built alone, with no file and no loading, which
// the export of 1000 cannot beat.
#pragma once

#include <vector>

#include "cli/bench/detail/bench_support.h"
#include "planning/bone/bone.h"
#include "planning/catalog/catalog.h"
#include "planning/plate/baseline.h"

namespace platefit {

inline constexpr int manyPlates = 1000;
inline constexpr const char* exportOneRow = "export, plan of 1 plate (whole command)";
inline constexpr const char* exportManyRow = "export, plan of 1000 plates (whole command)";
inline constexpr const char* shellsManyRow = "shells of 1000 plates built (no file)";

// Fails when a plan or an export cannot be written.
Status benchExport(const SurfaceSource& source, const Surface& surface, const Catalog& catalog,
                   const PlateSpec& plate, const std::vector<Placement>& placements, int runs,
                   Timings& timings);

} // namespace platefit
