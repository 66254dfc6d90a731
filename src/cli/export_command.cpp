// `platefit export`: every plate of a plan built on the plan's bone surface and
// written as STL, together or one file per plate.
#include <filesystem>

#include "cli/arguments.h"
#include "cli/cli.h"
#include "cli/commands.h"
#include "cli/input_surface.h"
#include "planning/plan.h"
#include "planning/plate_pipeline.h"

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

std::filesystem::path separatePath(const std::filesystem::path& out, std::size_t number,
                                   const std::string& article)
{
    std::filesystem::path path = out;
    path.replace_filename(out.stem().string() + "_" + std::to_string(number) + "_" + article +
                          out.extension().string());
    return path;
}

} // namespace

int runExport(std::span<const std::string> words, CliStreams& io)
{
    const std::vector<OptionSpec> options{
        {"plan", true}, {"out", true}, {"ascii", false}, {"separate", false}};
    const auto arguments = Arguments::parse(words, options);
    if (!arguments) {
        return usageError(io, kName, arguments.error());
    }
    const auto planPath = arguments->required("plan");
    const auto out = arguments->required("out");
    if (!planPath || !out) {
        return usageError(io, kName, !planPath ? planPath.error() : out.error());
    }
    const StlFormat format = arguments->flag("ascii") ? StlFormat::Ascii : StlFormat::Binary;
    const auto plan = loadPlan(*planPath);
    if (!plan) {
        return commandError(io, kName, ExitBadInput, plan.error());
    }
    if (plan->plates.empty()) {
        return commandError(io, kName, ExitBadInput, "plan '" + *planPath + "' has no plates");
    }
    const auto catalog = Catalog::builtin();
    if (!catalog) {
        return commandError(io, kName, ExitBadInput, catalog.error());
    }
    const auto input = loadInputSurface(surfaceSourceOf(*plan), io.err);
    if (!input) {
        return commandError(io, kName, ExitBadInput, input.error());
    }
    if (!plan->meshHash.empty()) {
        const auto hash = hashBoneSource(plan->meshPath);
        if (hash && *hash != plan->meshHash) {
            io.err << "warning: '" << plan->meshPath.string()
                   << "' has changed since the plan was saved (its hash differs)\n";
        }
    }
    TriMesh combined;
    std::size_t failed = 0;
    for (std::size_t i = 0; i < plan->plates.size(); ++i) {
        const PlannedPlate& planned = plan->plates[i];
        const PlateGeometry geometry = computePlate(*input->surface, *catalog, planned, true);
        if (!geometry.implant) {
            io.err << "platefit export: plate " << i + 1 << " (" << planned.article
                   << "): " << geometry.problem << '\n';
            ++failed;
            continue;
        }
        if (!arguments->flag("separate")) {
            appendMesh(combined, geometry.implant->shell);
            continue;
        }
        const auto path = separatePath(*out, i + 1, planned.article);
        if (Status written = writeStl(path, geometry.implant->shell, format); !written) {
            return commandError(io, kName, ExitBadInput, written.error());
        }
        io.out << "wrote " << path.string() << '\n';
    }
    if (!arguments->flag("separate") && !combined.empty()) {
        if (Status written = writeStl(*out, combined, format); !written) {
            return commandError(io, kName, ExitBadInput, written.error());
        }
        io.out << "wrote " << *out << " (" << plan->plates.size() - failed << " plates, "
               << combined.triangles.size() << " triangles)\n";
    }
    if (failed > 0) {
        return commandError(io, kName, ExitPlacementFailed,
                            std::to_string(failed) + " of " + std::to_string(plan->plates.size()) +
                                " plates could not be built");
    }
    return ExitOk;
}

} // namespace platefit
