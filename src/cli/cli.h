// The headless command line: `platefit <subcommand> ...`.
#pragma once

#include <string_view>

#include "planning/exit_codes.h"

namespace platefit {

// True when argv[1] names a subcommand (so main runs the CLI, not the viewer).
bool isSubcommand(std::string_view name);

// argv[1] is the subcommand.
int runCli(int argc, char** argv);

} // namespace platefit
