// Where a plan's templates are written: all in one STL, or one file per
// template named after it (T.stl gives T_1.stl, T_2.stl, ...).
#pragma once

#include <cstddef>
#include <filesystem>
#include <vector>

#include "core/expected.h"
#include "planning/template/bending_template.h"

namespace platefit {

// The file of template `number` (from 1) when each has its own: T.stl gives
// T_1.stl (the extension of out, .stl when it has none).
std::filesystem::path separateTemplatePath(const std::filesystem::path& out, std::size_t number);

// The files writeTemplates writes for `count` templates.
std::vector<std::filesystem::path> templatePaths(const std::filesystem::path& out, std::size_t count,
                                                 bool separate);

// Writes the templates' shells as binary STL, in LPS as the plan is; returns
// the files written.
Expected<std::vector<std::filesystem::path>> writeTemplates(const std::vector<BendingTemplate>& templates,
                                                            const std::filesystem::path& out, bool separate);

} // namespace platefit
