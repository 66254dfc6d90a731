// The process's exit codes, shared by the headless subcommands and the viewer
// (kept in this lower layer so both may use them).
#pragma once

namespace platefit {

enum ExitCode : int { ExitOk = 0, ExitUsage = 2, ExitBadInput = 3, ExitPlacementFailed = 4 };

} // namespace platefit
