// Whole-file reads and crash-safe writes, shared by every reader and writer of
// the program (meshes, plans) so they fail the same way with the same messages.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>

#include "geometry/expected.h"

namespace platefit {

// "'dir/x.stl'": how messages name a file.
std::string quotedPath(const std::filesystem::path& path);

// "cannot read 'dir/x.stl': ", the start of every reader's error message.
std::string cannotRead(const std::filesystem::path& path);

// The file's bytes. Fails with "cannot read 'x': <reason>" when the file is
// missing, is a directory or cannot be read; an empty file is not an error here.
Expected<std::string> readWholeFile(const std::filesystem::path& path);

// Writes bytes to a temporary file beside path, flushes it to disk and renames
// it over path, so a failure never leaves half a file (the old one survives).
// Fails with "cannot write 'x': <reason>".
Status writeFileAtomically(const std::filesystem::path& path, std::string_view bytes);

} // namespace platefit
