// Entry point: a subcommand runs the headless CLI, anything else opens the viewer.
// Running out of memory ends either with a message, never with abort(). The
// CLI's table gets the subcommands of the layers it may not use (report, which
// draws; viewer, the window) here, where every layer may be used.
#include <algorithm>
#include <cstdio>
#include <iostream>
#include <new>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "app/window/viewer.h"
#include "cli/cli.h"
#include "report/report_command.h"

namespace {

// The viewer is a subcommand too (`platefit viewer ...`, so help and the man
// page list its options), and the default when the first word is not one.
int runViewerCommand(std::span<const std::string> words, platefit::CliStreams& io)
{
    auto options = platefit::parseViewerOptions(std::vector<std::string>(words.begin(), words.end()));
    if (!options) {
        io.err << "platefit: " << options.error() << '\n' << platefit::viewerUsage();
        return platefit::ExitUsage;
    }
    if (options->help) {
        io.out << platefit::viewerUsage();
        return platefit::ExitOk;
    }
    return platefit::runViewer(*options);
}

int run(int argc, char** argv)
{
    std::vector<platefit::Subcommand> table(platefit::subcommands().begin(), platefit::subcommands().end());
    table.push_back(platefit::reportSubcommand());
    table.push_back({"viewer", "open the 3D viewer (also when the first argument is no subcommand)",
                     [] { return std::string_view(platefit::viewerUsage()); }, runViewerCommand});
    if (argc > 1 && platefit::isSubcommand(argv[1], table)) {
        return platefit::runCli(argc, argv, table);
    }
    const std::vector<std::string> words(argv + std::min(argc, 1), argv + argc);
    platefit::CliStreams io{std::cout, std::cerr};
    return runViewerCommand(words, io);
}

} // namespace

int main(int argc, char** argv)
{
    // A file that needs more memory than there is ends the program with a
    // message and the exit code of an unreadable input, never with abort();
    // outputs are written through temporary files, so none is left half written.
    try {
        return run(argc, argv);
    } catch (const std::bad_alloc&) {
        std::fputs("platefit: not enough memory to open the input; nothing was written\n", stderr);
        return platefit::ExitBadInput;
    }
}
