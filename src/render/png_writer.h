// Writes RGBA8 images (top row first) as PNG: screenshots and test failures.
#pragma once

#include <cstdint>
#include <filesystem>
#include <span>

#include "core/expected.h"

namespace platefit {

Status writePng(const std::filesystem::path& path, int width, int height, std::span<const std::uint8_t> rgba);

} // namespace platefit
