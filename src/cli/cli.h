// The headless command line: `platefit <subcommand> ...`.
#pragma once

namespace platefit {

// Exit codes shared by every subcommand.
enum ExitCode : int { ExitOk = 0, ExitUsage = 2, ExitBadInput = 3, ExitPlacementFailed = 4 };

int runCli(int argc, char** argv);

} // namespace platefit
