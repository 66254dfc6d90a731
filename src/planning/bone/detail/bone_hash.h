// The hash a plan stores of its bone surface's input, so that opening the plan
// on changed input can warn that its plates may no longer fit.
#pragma once

#include <filesystem>
#include <string>

#include "core/expected.h"

namespace platefit {

// FNV-1a 64 of a file's bytes, as 16 hex digits.
Expected<std::string> hashFile(const std::filesystem::path& path);

// The hash of everything the bone surface at path is made from: a surface or a
// one-file volume hashes as hashFile (so plans that stored that stay valid); a
// header with a detached data file or a DICOM folder hashes each of its files'
// names and bytes in turn, so a change to any of them changes the hash.
Expected<std::string> hashBoneSource(const std::filesystem::path& path);

} // namespace platefit
