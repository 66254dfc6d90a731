// Users' catalogs the catalog tests write: a file in its own scratch folder,
// the built-in plates' ring dimensions as plates.json fields, and the check
// that a bad one is refused with its file and problem named.
#pragma once

#include <filesystem>
#include <string>

namespace platefit::test {

inline constexpr const char* kRingDimensions =
    R"("thickness": 1.0, "ring_outer_diameter": 5.0, "hole_diameter": 2.1,
    "countersink_diameter": 3.6, "bar_width": 2.0)";

// Writes `text` to `name` in a scratch folder of its own.
std::filesystem::path writeCatalogFile(const std::string& name, const std::string& text);

// Writes `text` to `name` and checks that reading it fails with a message
// naming the file and holding `problem`; returns that message.
std::string checkRefused(const std::string& name, const std::string& text, const std::string& problem);

} // namespace platefit::test
