// The headless command line: `platefit <subcommand> ...`.
#pragma once

#include <string_view>

namespace platefit {

// Exit codes shared by every subcommand.
enum ExitCode : int { ExitOk = 0, ExitUsage = 2, ExitBadInput = 3, ExitPlacementFailed = 4 };

// True when argv[1] names a subcommand (so main runs the CLI, not the viewer).
bool isSubcommand(std::string_view name);

// argv[1] is the subcommand.
int runCli(int argc, char** argv);

} // namespace platefit
