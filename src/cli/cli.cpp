// Subcommand dispatch and the top-level help. Adding a subcommand is one line in
// the table below (and its run function and usage text in its own file); a
// subcommand of a layer the CLI may not use (`report` draws with render/) is
// added to the table by main, which may use both.
#include "cli/cli.h"

#include <algorithm>
#include <array>
#include <iostream>
#include <string>
#include <vector>

#include "cli/commands.h"
#include "cli/detail/terminal_progress.h"
#include "core/version.h"

namespace platefit {

namespace {

constexpr std::array kSubcommands{
    Subcommand{"plates", "list the plate catalog (article, holes, length)", platesUsage, runPlates},
    Subcommand{"place", "place one plate on a bone surface; write its STL, report, plan", placeUsage,
               runPlace},
    Subcommand{"export", "build every plate of a plan and write STL", exportUsage, runExport},
    Subcommand{"template", "write bending templates: the bone under a plan's kept plates (STL)",
               templateUsage, runTemplate},
    Subcommand{"fragments", "list the bone's fragments: its connected pieces, largest first", fragmentsUsage,
               runFragments},
    Subcommand{"reduce", "move a fragment back into place, by hand or onto the mirrored other side",
               reduceUsage, runReduce},
    Subcommand{"bench", "time loading, BVH, baselines, implants; compare with brute force", benchUsage,
               runBench},
    Subcommand{"convert", "turn a CT volume into its bone surface (STL)", convertUsage, runConvert},
    Subcommand{"bench-volume", "time reading a synthetic 512x512x300 CT and extracting its bone",
               benchVolumeUsage, runBenchVolume},
};

bool isHelpWord(std::string_view word) { return word == "help" || word == "--help" || word == "-h"; }

bool isVersionWord(std::string_view word) { return word == "--version"; }

const Subcommand* findSubcommand(std::string_view name, std::span<const Subcommand> table)
{
    for (const Subcommand& command : table) {
        if (command.name == name) {
            return &command;
        }
    }
    return nullptr;
}

void printHelp(std::ostream& out, std::span<const Subcommand> table)
{
    out << "usage: platefit <subcommand> [options]\n"
           "       platefit <subcommand> --help\n"
           "       platefit --version   (prints platefit's version and the git commit it was built from)\n"
           "       platefit [MESH | PLAN.json] [options]   (opens the viewer, see platefit viewer --help)\n\n"
           "subcommands:\n";
    for (const Subcommand& command : table) {
        out << "  " << command.name << std::string(14 - std::min<std::size_t>(command.name.size(), 13), ' ')
            << command.summary << '\n';
    }
    out << "\nOn a terminal, long work (reading a volume, its isosurface, loading a large mesh,\n"
           "an export, the report's pictures) shows a progress line on stderr; --quiet after\n"
           "the subcommand, or a pipe, leaves it out.\n"
           "\nexit codes: 0 ok, 2 usage error, 3 unreadable input (or unwritable output),\n"
           "            4 placement failed (the message says where and why)\n"
           "lengths are in mm.\n";
}

} // namespace

std::span<const Subcommand> subcommands() { return kSubcommands; }

bool isSubcommand(std::string_view name, std::span<const Subcommand> table)
{
    return isHelpWord(name) || isVersionWord(name) || findSubcommand(name, table) != nullptr;
}

int usageError(CliStreams& io, std::string_view command, const std::string& message)
{
    io.err << "platefit " << command << ": " << message << "\n(see 'platefit " << command << " --help')\n";
    return ExitUsage;
}

int commandError(CliStreams& io, std::string_view command, int code, const std::string& message)
{
    io.err << "platefit " << command << ": " << message << '\n';
    return code;
}

int runCommand(std::span<const std::string> words, CliStreams& io, std::span<const Subcommand> table)
{
    if (words.empty()) {
        printHelp(io.err, table);
        return ExitUsage;
    }
    if (isHelpWord(words[0])) {
        if (words.size() > 1) {
            if (const Subcommand* command = findSubcommand(words[1], table)) {
                io.out << command->usage();
                return ExitOk;
            }
            io.err << "platefit: no subcommand '" << words[1] << "'\n";
            printHelp(io.err, table);
            return ExitUsage;
        }
        printHelp(io.out, table);
        return ExitOk;
    }
    if (isVersionWord(words[0])) {
        io.out << "platefit " << platefitVersion() << '\n';
        return ExitOk;
    }
    const Subcommand* command = findSubcommand(words[0], table);
    if (!command) {
        io.err << "platefit: no subcommand '" << words[0] << "'\n";
        printHelp(io.err, table);
        return ExitUsage;
    }
    std::vector<std::string> arguments;
    bool quiet = false;
    for (const std::string& word : words.subspan(1)) {
        if (word == "--help" || word == "-h") {
            io.out << command->usage();
            return ExitOk;
        }
        if (word == "--quiet") {
            quiet = true; // every subcommand's: no progress line
        } else {
            arguments.push_back(word);
        }
    }
    CliStreams commandIo{io.out, io.err, quiet ? nullptr : io.progress};
    return command->run(arguments, commandIo);
}

int runCli(int argc, char** argv, std::span<const Subcommand> table)
{
    const std::vector<std::string> words(argv + std::min(argc, 1), argv + argc);
    TerminalProgress line(stderr);
    CliStreams io{std::cout, std::cerr, stderrIsTerminal() ? &line : nullptr};
    return runCommand(words, io, table);
}

} // namespace platefit
