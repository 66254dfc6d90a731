// `platefit plates`: the plate catalog, one plate per line.
#include <cstdio>

#include "cli/arguments.h"
#include "cli/cli.h"
#include "cli/commands.h"
#include "planning/catalog/catalog.h"

namespace platefit {

std::string_view platesUsage()
{
    return R"(usage: platefit plates

Lists the plate catalog, one plate per line: article, number of holes, overall
length in mm, hole pitches in mm, description.
)";
}

int runPlates(std::span<const std::string> words, CliStreams& io)
{
    const auto arguments = Arguments::parse(words, {});
    if (!arguments) {
        return usageError(io, "plates", arguments.error());
    }
    const auto catalog = Catalog::builtin();
    if (!catalog) {
        return commandError(io, "plates", ExitBadInput, catalog.error());
    }
    for (const PlateSpec& plate : catalog->plates()) {
        std::string pitches;
        for (float pitch : plate.pitches) {
            char text[32];
            std::snprintf(text, sizeof text, "%s%g", pitches.empty() ? "" : ",", pitch);
            pitches += text;
        }
        char line[256];
        std::snprintf(line, sizeof line, "%-8s %2d holes %6.1f mm  pitches %-12s %s\n", plate.id.c_str(),
                      plate.holes(), plate.overallLength(), pitches.c_str(), plate.description.c_str());
        io.out << line;
    }
    return ExitOk;
}

} // namespace platefit
