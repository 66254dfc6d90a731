// The loading rows of `platefit bench`: a surface file read, cleaned, welded and
// given normals, the weld alone, the BVH, and a plain read of the same file's
// bytes (as `cat` would do it, warm) to compare loading against.
#pragma once

#include <filesystem>
#include <memory>
#include <optional>

#include "cli/bench/detail/bench_support.h"
#include "cli/commands.h"
#include "planning/bone/bone.h"
#include "planning/bone/surface.h"

namespace platefit {

// The surface subdivided n times and written to file (so loading is measured
// on a file of that size, as a user's would be).
Expected<SurfaceSource> subdividedSource(const SurfaceSource& source, int subdivisions,
                                         const std::filesystem::path& file, Timings& timings, CliStreams& io);

inline constexpr const char* loadRow = "load (read+clean+weld+normals)";
inline constexpr const char* catRow = "cat (the file's bytes, warm)";

// Times loading runs times; the surface of the last run.
Expected<std::shared_ptr<const Surface>> benchLoading(const SurfaceSource& source, int runs, Timings& timings,
                                                      CliStreams& io);

} // namespace platefit
