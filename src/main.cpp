// Entry point: a subcommand runs the headless CLI, anything else opens the viewer.
#include <cstdio>
#include <string>
#include <vector>

#include "app/viewer.h"
#include "cli/cli.h"

int main(int argc, char** argv)
{
    if (argc > 1 && platefit::isSubcommand(argv[1])) {
        return platefit::runCli(argc, argv);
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
