// `platefit export`: every plate of a plan built on the plan's bone surface and
// written as STL, together or one file per plate.
#include <filesystem>

#include "cli/arguments.h"
#include "cli/cli.h"
#include "cli/commands.h"
#include "cli/plan_input.h"
#include "planning/export_plates.h"

namespace platefit {

std::string_view exportUsage()
{
    return R"(usage: platefit export --plan PLAN.json --out PLATES.stl [--ascii] [--separate]

Builds every plate of the plan (kept or not) on the plan's bone surface and
writes them as STL.

  --plan PLAN.json  the plan; its surface path is taken relative to the plan's folder
  --out FILE.stl    all plates in one file
  --ascii           write ASCII STL instead of binary
  --separate        one file per plate instead, named after --out with the plate's
                    number in the plan (from 1) and article:
                    --out PLATES.stl gives PLATES_1_M-4322.stl, PLATES_2_M-4138.stl, ...

A plate that cannot be built is reported by number and article and left out;
the others are still written, and the exit code is 4.

exit codes: 0 ok, 2 usage, 3 unreadable plan or surface, or unwritable output,
            4 some plate could not be built
)";
}

namespace {

constexpr std::string_view kName = "export";

} // namespace

int runExport(std::span<const std::string> words, CliStreams& io)
{
    const auto parsed = parsePlanAndOut(words, {{"ascii", false}, {"separate", false}});
    if (!parsed) {
        return usageError(io, kName, parsed.error());
    }
    const std::string& out = parsed->out;
    auto input = loadPlanInput(parsed->plan, io.err);
    if (!input) {
        return commandError(io, kName, ExitBadInput, input.error());
    }
    std::vector<ExportPlate> plates;
    for (const PlannedPlate& planned : input->plan.plates) {
        plates.push_back({planned, nullptr});
    }
    const ExportOptions exportOptions{out, parsed->arguments.flag("separate"),
                                      parsed->arguments.flag("ascii") ? StlFormat::Ascii : StlFormat::Binary};
    const auto exported = exportPlates(input->bone, input->catalog, plates, exportOptions);
    if (!exported) {
        return commandError(io, kName, ExitBadInput, exported.error());
    }
    for (const PlateExportFailure& failure : exported->failed) {
        io.err << "platefit export: " << failure.describe() << '\n';
    }
    if (exportOptions.separate) {
        for (const auto& path : exported->written) {
            io.out << "wrote " << path.string() << '\n';
        }
    } else if (!exported->written.empty()) {
        io.out << "wrote " << out << " (" << exported->platesWritten
               << (exported->platesWritten == 1 ? " plate, " : " plates, ") << exported->triangles
               << " triangles)\n";
    }
    if (!exported->failed.empty()) {
        return commandError(io, kName, ExitPlacementFailed,
                            std::to_string(exported->failed.size()) + " of " + std::to_string(plates.size()) +
                                " plates could not be built");
    }
    return ExitOk;
}

} // namespace platefit
