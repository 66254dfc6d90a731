// Entry point: a subcommand runs the headless CLI, anything else opens the viewer.
// Running out of memory ends either with a message, never with abort(). The
// CLI's table gets the subcommands of the layers it may not use (report, which
// draws) here, where every layer may be used.
#include <cstdio>
#include <new>
#include <string>
#include <vector>

#include "app/window/viewer.h"
#include "cli/cli.h"
#include "report/report_command.h"

namespace {

int run(int argc, char** argv)
{
    std::vector<platefit::Subcommand> table(platefit::subcommands().begin(), platefit::subcommands().end());
    table.push_back(platefit::reportSubcommand());
    if (argc > 1 && platefit::isSubcommand(argv[1], table)) {
        return platefit::runCli(argc, argv, table);
    }
    auto options = platefit::parseViewerOptions(std::vector<std::string>(argv + 1, argv + argc));
    if (!options) {
        std::fprintf(stderr, "platefit: %s\n%s", options.error().c_str(), platefit::viewerUsage());
        return platefit::ExitUsage;
    }
    if (options->help) {
        std::fputs(platefit::viewerUsage(), stdout);
        return platefit::ExitOk;
    }
    return platefit::runViewer(*options);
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
