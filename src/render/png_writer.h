// RGBA8 images (top row first) as PNG: screenshots, test failures and the
// report's pictures (written beside it, or embedded in its page).
#pragma once

#include <cstdint>
#include <filesystem>
#include <span>
#include <string>

#include "core/expected.h"

namespace platefit {

// The PNG file's bytes; fails when rgba is not width x height pixels.
Expected<std::string> encodePng(int width, int height, std::span<const std::uint8_t> rgba);

Status writePng(const std::filesystem::path& path, int width, int height, std::span<const std::uint8_t> rgba);

} // namespace platefit
