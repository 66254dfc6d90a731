// The files CMake embeds from rings/ into platefit_core (cmake/embed_files.cmake),
// so the program never looks for its catalog or ring meshes at run time.
#pragma once

#include <string_view>

namespace platefit::embedded {

// The text of rings/<key> ("plates.json", "ring_end.obj"); empty when there is no such file.
std::string_view rings(std::string_view key);

} // namespace platefit::embedded
