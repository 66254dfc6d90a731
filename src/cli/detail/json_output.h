// A JSON document a subcommand writes (`place --json`, `export --json`): to a
// file, atomically, or to standard output for '-'.
#pragma once

#include <string>

#include <glm/glm.hpp>
#include <nlohmann/json.hpp>

#include "cli/commands.h"
#include "core/expected.h"

namespace platefit {

// A point or direction as [x, y, z].
inline nlohmann::json pointJson(const glm::dvec3& v) { return nlohmann::json::array({v.x, v.y, v.z}); }

Status writeJsonOutput(const std::string& path, const nlohmann::json& document, CliStreams& io);

} // namespace platefit
