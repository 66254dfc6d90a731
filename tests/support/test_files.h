// Files for tests: a fresh scratch folder per test and quick writers, so IO
// tests never touch the source tree.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>

namespace platefit::test {

// An empty folder named name under PLATEFIT_TEST_OUTPUT_DIR (or the system's
// temporary folder), emptied first if it exists.
std::filesystem::path scratchDir(const std::string& name);

// The folder under PLATEFIT_TEST_OUTPUT_DIR (or the system's temporary folder)
// where tests leave what a person may want to look at after a run (reports,
// meshes, command lines); created when missing, never emptied.
std::filesystem::path outputDir();

// Writes bytes to path as they are (binary), replacing what was there.
void writeBytes(const std::filesystem::path& path, std::string_view bytes);

// The folder of shared test data (skull_yahoo.stl), which may be absent.
std::filesystem::path sharedDataDir();

} // namespace platefit::test
