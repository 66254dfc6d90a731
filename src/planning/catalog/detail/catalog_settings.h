// The catalog-wide parts of plates.json: the path's limits, the fit's
// thresholds and the plate systems (screws, smallest bend radius). Every number
// is range-checked with a message naming the file and field; a part the file
// leaves out takes the defaults of catalog.h (older catalogs stay readable).
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "planning/catalog/catalog.h"

namespace platefit {

// `where` names the file in messages: "plate catalog 'plates.json'".
Expected<CatalogSettings> parseCatalogSettings(const nlohmann::json& document, const std::string& where);

// The "systems" list; empty when the file has none (every plate then takes PlateSystem's defaults).
Expected<std::vector<PlateSystem>> parsePlateSystems(const nlohmann::json& document,
                                                     const std::string& where);

// The system a plate names in its "system" field; with no field, the one system
// the file lists (or the default one when it lists none).
Expected<PlateSystem> systemOfPlate(const nlohmann::json& plate, const std::vector<PlateSystem>& systems,
                                    const std::string& where);

} // namespace platefit
