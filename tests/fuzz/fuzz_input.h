// The bytes libFuzzer hands a target, written to a file of the right
// extension for the readers that take a path. Each fuzzing process has its own
// file (in /dev/shm when there is one, so an execution costs no disk write).
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

namespace platefit::fuzz {

// The file, rewritten with data; `extension` picks the reader (".nrrd").
std::filesystem::path inputFile(const std::uint8_t* data, std::size_t size, std::string_view extension,
                                std::string_view prefix = {});

inline std::string_view asText(const std::uint8_t* data, std::size_t size)
{
    return {reinterpret_cast<const char*>(data), size};
}

} // namespace platefit::fuzz
