// Where the viewer finds the sample skull it opens when started without a file:
// beside the program, at a path relative to it that CMake gives (installed:
// bin/../share/platefit/; in the build tree: sample/), so a copy installed
// under any prefix finds its own and no path into the source or build tree is
// compiled in.
#pragma once

#include <filesystem>
#include <optional>

namespace platefit {

// Empty when there is no sample beside the program.
std::optional<std::filesystem::path> findSampleVolume();

} // namespace platefit
