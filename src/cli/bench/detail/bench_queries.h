// The query rows of `platefit bench`: 1024 picks one by one (64 bundles of 16
// parallel rays 1 mm apart, as under a ring), the same rays in packets of
// sixteen, and the closest point to each hit moved 2 mm off the surface, on a
// surface (the bone as loaded, and the bone in pieces with one moved, to
// compare).
#pragma once

#include <string>

#include "cli/bench/detail/bench_support.h"
#include "planning/bone/surface.h"

namespace platefit {

inline constexpr const char* pickRow = "pick, 1024 rays one by one";
inline constexpr const char* packetRow = "pick, 1024 rays in packets of 16";
inline constexpr const char* closestRow = "closest point, 2 mm off each hit";

// The three rows, each name followed by `suffix`, timed runs times.
void benchQueries(const Surface& surface, const std::string& suffix, int runs, Timings& timings);

} // namespace platefit
