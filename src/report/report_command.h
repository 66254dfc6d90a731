// `platefit report --plan PLAN.json --out REPORT.md`: the CLI subcommand of the
// report layer. The CLI may not draw (it does not use render/), so main adds
// this entry to the CLI's subcommand table (cli/cli.h).
#pragma once

#include <span>
#include <string>
#include <string_view>

#include "cli/commands.h"

namespace platefit {

std::string_view reportUsage();
int runReport(std::span<const std::string> arguments, CliStreams& io);

// The table entry main adds: {"report", its summary, reportUsage, runReport}.
Subcommand reportSubcommand();

} // namespace platefit
