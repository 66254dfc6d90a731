// The catalog's two text formats: plates.json (the plate list) and the ring
// element OBJs (faces plus each port as a named four-vertex `l` loop).
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "planning/catalog/catalog.h"

namespace platefit {

// 2: plates get an id, a group and either pitches or a layout; 1 (pitches
// only, each plate named by its article) still reads.
inline constexpr int plateCatalogFormatVersion = 2;
inline constexpr int oldestPlateCatalogFormatVersion = 1;

struct ParsedCatalog {
    std::vector<PlateSpec> plates;
    CatalogSettings settings;
};

// Parses and validates a plates.json text; `source` names it in messages.
Expected<ParsedCatalog> parseCatalog(std::string_view json, const std::string& source);
// The same, its plates only.
Expected<std::vector<PlateSpec>> parsePlates(std::string_view json, const std::string& source);

// "port_-z" for the local axis -Z. A port off the axes (a bar of a shaped
// plate) is named by its angle about +Y from +X toward +Z, degrees in
// [-180, 180] to 4 decimals: "port_45deg", "port_-120.9638deg".
std::string portName(const glm::vec3& axis);
// The axis a port name stands for; empty for a name that is neither
// "port_" + sign + axis nor "port_" + angle + "deg".
std::optional<glm::vec3> portDirection(const std::string& name);

// Reads a ring element from OBJ text; `source` names it in messages.
Expected<RingElement> parseRingObj(std::string_view text, const std::string& source);

// The OBJ text of a ring element, byte for byte the same for the same element.
// Port names must be axis names such as "port_-z". `comment` heads the file.
std::string ringObjText(const RingElement& ring, const std::string& comment);

} // namespace platefit
