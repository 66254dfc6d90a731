// What the volume readers share: reading a file whole (inflating it when it is
// gzip-compressed), inflating a compressed payload, and picking apart the
// "key: value" / "key = value" text headers of NRRD, MetaImage and INRIMAGE.
#pragma once

#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "geometry/expected.h"

namespace platefit {

// The file's bytes; when they start with the gzip magic they are inflated first.
Expected<std::vector<char>> readFileBytes(const std::filesystem::path& path);

// Inflates a gzip or zlib stream. expectedSize is a hint (0: unknown).
Expected<std::vector<char>> inflateBytes(const std::filesystem::path& path, const char* data,
                                         std::size_t size, std::size_t expectedSize);

bool isGzip(const char* data, std::size_t size);

// One header field, key as written (trimmed), value trimmed.
struct HeaderField {
    std::string key;
    std::string value;
};

// Splits lines of text at the first separator; lines without it (and empty ones) are skipped.
std::vector<HeaderField> parseHeaderFields(std::string_view text, char separator);

// The value of a key, compared without regard to case.
std::optional<std::string> findField(const std::vector<HeaderField>& fields, std::string_view key);

// All numbers in a text, ignoring brackets, commas and parentheses: "(1,0,0) (0,1,0)" gives 6.
// Returns nothing when a word is not a number.
std::optional<std::vector<double>> parseNumbers(std::string_view text);

std::string lowercase(std::string_view text);

} // namespace platefit
