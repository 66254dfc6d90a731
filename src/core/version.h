// platefit's version, the one answer for `platefit --version`, the report and
// the viewer's About line: the project's version in CMake and, when it was built
// from a git checkout, the commit ("0.1 (git 64b14b4)"). Its definition is
// written at build time by cmake/write_version.cmake.
#pragma once

#include <string_view>

namespace platefit {

std::string_view platefitVersion();

} // namespace platefit
