// The volume benchmark: a synthetic head CT (16-bit, skull with porous bone)
// written to a temporary NRRD, then read and turned into the bone surface,
// timed as a whole and in parts.
#pragma once

#include <filesystem>
#include <ostream>

#include <glm/glm.hpp>

#include "core/expected.h"

namespace platefit {

struct VolumeBenchOptions {
    glm::ivec3 dims{512, 512, 300};
    int runs = 3;
    int step = 1;
    int threads = 0;               // 0: one per hardware thread
    std::filesystem::path scratch; // where the temporary NRRD goes; empty: the system temp folder
    std::filesystem::path keep;    // write the NRRD here and keep it; empty: a temporary file
};

// Prints a table of medians to out. Fails when the temporary file cannot be written.
Status runVolumeBenchmark(const VolumeBenchOptions& options, std::ostream& out);

} // namespace platefit
