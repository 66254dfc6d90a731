// Users' catalogs the catalog tests write: a file in its own scratch folder,
// and the built-in plates' ring dimensions as plates.json fields.
#pragma once

#include <filesystem>
#include <string>

namespace platefit::test {

inline constexpr const char* kRingDimensions =
    R"("thickness": 1.0, "ring_outer_diameter": 5.0, "hole_diameter": 2.1,
    "countersink_diameter": 3.6, "bar_width": 2.0)";

// Writes `text` to `name` in a scratch folder of its own.
std::filesystem::path writeCatalogFile(const std::string& name, const std::string& text);

} // namespace platefit::test
