// A JSON document a subcommand writes (`place --json`, `export --json`): to a
// file, atomically, or to standard output for '-'.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "cli/commands.h"
#include "core/expected.h"

namespace platefit {

Status writeJsonOutput(const std::string& path, const nlohmann::json& document, CliStreams& io);

} // namespace platefit
