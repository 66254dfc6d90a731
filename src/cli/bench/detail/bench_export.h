// The export rows of `platefit bench`: the whole `platefit export` of a plan
// with one plate and of one with 1000 (loading the bone, building and writing
// every plate), so their ratio says what a plate costs beyond the fixed work;
// and the 1000 plates' shells built alone, with no file and no loading, which
// the export of 1000 cannot beat. And the whole `platefit template` of a plan of
// four plates.
#pragma once

#include <vector>

#include "cli/bench/detail/bench_support.h"
#include "planning/bone/bone.h"
#include "planning/catalog/catalog.h"
#include "planning/plan/plan.h"
#include "planning/plate/baseline.h"

namespace platefit {

inline constexpr int manyPlates = 1000;
inline constexpr const char* exportOneRow = "export, plan of 1 plate (whole command)";
inline constexpr const char* exportManyRow = "export, plan of 1000 plates (whole command)";
inline constexpr const char* shellsManyRow = "shells of 1000 plates built (no file)";
inline constexpr int templatePlates = 4;
inline constexpr const char* templateRow = "template, plan of 4 plates (whole command)";

// count plates at the placements in turn, each aimed a little further round, kept.
Plan benchPlan(const SurfaceSource& source, const PlateSpec& plate, const std::vector<Placement>& placements,
               int count);

// Fails when a plan or an export cannot be written.
Status benchExport(const SurfaceSource& source, const Surface& surface, const Catalog& catalog,
                   const PlateSpec& plate, const std::vector<Placement>& placements, int runs,
                   Timings& timings);

// Fails when the plan cannot be written or a template cannot be made.
Status benchTemplate(const SurfaceSource& source, const PlateSpec& plate,
                     const std::vector<Placement>& placements, int runs, Timings& timings);

} // namespace platefit
