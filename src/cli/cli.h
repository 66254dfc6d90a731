// The headless command line: `platefit <subcommand> ...`.
#pragma once

#include <span>
#include <string_view>

#include "cli/commands.h"
#include "planning/pipeline/exit_codes.h"

namespace platefit {

// True when argv[1] names a subcommand of table (so main runs the CLI, not the
// viewer). main passes the CLI's own subcommands with those it adds.
bool isSubcommand(std::string_view name, std::span<const Subcommand> table = subcommands());

// argv[1] is the subcommand.
int runCli(int argc, char** argv, std::span<const Subcommand> table = subcommands());

} // namespace platefit
