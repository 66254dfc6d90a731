// The subcommands and what they share: the output streams (so tests can run a
// command in-process and read what it printed) and the table main dispatches on.
#pragma once

#include <ostream>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "core/progress.h"

namespace platefit {

struct CliStreams {
    std::ostream& out;
    std::ostream& err;
    Progress* progress = nullptr; // the progress line on a terminal; none in a pipe, with --quiet or in tests
};

struct Subcommand {
    std::string_view name;
    std::string_view summary;    // one line for `platefit --help`
    std::string_view (*usage)(); // the text of `platefit <name> --help`
    int (*run)(std::span<const std::string> arguments, CliStreams& io);
};

// Every subcommand, in the order help lists them.
std::span<const Subcommand> subcommands();

// words[0] is the subcommand of table; the rest are its arguments. Returns the exit code.
int runCommand(std::span<const std::string> words, CliStreams& io,
               std::span<const Subcommand> table = subcommands());

// Prints "platefit <command>: <message>" and a hint; returns ExitUsage.
int usageError(CliStreams& io, std::string_view command, const std::string& message);
// Prints "platefit <command>: <message>"; returns code.
int commandError(CliStreams& io, std::string_view command, int code, const std::string& message);

std::string_view platesUsage();
int runPlates(std::span<const std::string> arguments, CliStreams& io);
std::string_view placeUsage();
int runPlace(std::span<const std::string> arguments, CliStreams& io);
std::string_view exportUsage();
int runExport(std::span<const std::string> arguments, CliStreams& io);
std::string_view templateUsage();
int runTemplate(std::span<const std::string> arguments, CliStreams& io);
std::string_view fragmentsUsage();
int runFragments(std::span<const std::string> arguments, CliStreams& io);
std::string_view reduceUsage();
int runReduce(std::span<const std::string> arguments, CliStreams& io);
std::string_view benchUsage();
int runBench(std::span<const std::string> arguments, CliStreams& io);
std::string_view convertUsage();
int runConvert(std::span<const std::string> arguments, CliStreams& io);
std::string_view benchVolumeUsage();
int runBenchVolume(std::span<const std::string> arguments, CliStreams& io);

} // namespace platefit
