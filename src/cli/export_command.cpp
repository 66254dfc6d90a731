// `platefit export`: every plate of a plan built on the plan's bone surface and
// written as STL, together or one file per plate.
#include <filesystem>
#include <optional>

#include "cli/arguments.h"
#include "cli/cli.h"
#include "cli/commands.h"
#include "cli/detail/json_output.h"
#include "cli/plan_input.h"
#include "planning/pipeline/export_plates.h"
#include "planning/pipeline/plate_report.h"

namespace platefit {

std::string_view exportUsage()
{
    return R"(usage: platefit export --plan PLAN.json [--out PLATES.stl [--ascii] [--separate]]
                       [--json REPORT.json] [--bone BONE.stl]

Builds every plate of the plan (kept or not) on the plan's bone surface and
writes them as STL, and its fit report as JSON; at least one of --out, --json
and --bone. The plan's bone has its fragments where the plan moved them.

  --plan PLAN.json  the plan; its surface path is taken relative to the plan's folder
  --out FILE.stl    all plates in one file
  --ascii           write ASCII STL instead of binary
  --separate        one file per plate instead, named after --out with the plate's
                    number in the plan (from 1) and article:
                    --out PLATES.stl gives PLATES_1_M-4322.stl, PLATES_2_M-4138.stl, ...
  --bone BONE.stl   the plan's bone as the plates sit on it: every fragment in its
                    planned place (the reduced bone a surgeon prints to pre-bend
                    on; --ascii applies too)
  --json REPORT.json  {"plates": [...]}: one report per plate in plan order, as
                    'platefit place --json' writes it (rings with their screws,
                    bridges, spans, fit with its verdict and reasons, timings_ms);
                    '-' for standard output

A plate that cannot be built is reported by number and article and left out of
the STL (its report says why); the others are still written, and the exit code is 4.

exit codes: 0 ok, 2 usage, 3 unreadable plan or surface, or unwritable output,
            4 some plate could not be built
)";
}

namespace {

constexpr std::string_view kName = "export";

void printWritten(const ExportResult& exported, const ExportOptions& options, CliStreams& io)
{
    if (options.separate) {
        for (const auto& path : exported.written) {
            io.out << "wrote " << path.string() << '\n';
        }
    } else if (!exported.written.empty()) {
        io.out << "wrote " << options.out.string() << " (" << exported.platesWritten
               << (exported.platesWritten == 1 ? " plate, " : " plates, ") << exported.triangles
               << " triangles)\n";
    }
}

} // namespace

int runExport(std::span<const std::string> words, CliStreams& io)
{
    const std::vector<OptionSpec> options{{"plan", true},      {"out", true},  {"ascii", false},
                                          {"separate", false}, {"json", true}, {"bone", true}};
    const auto arguments = Arguments::parse(words, options);
    if (!arguments) {
        return usageError(io, kName, arguments.error());
    }
    const auto planPath = arguments->required("plan");
    if (!planPath) {
        return usageError(io, kName, planPath.error());
    }
    const std::string* out = arguments->value("out");
    const std::string* json = arguments->value("json");
    const std::string* boneOut = arguments->value("bone");
    if (!out && !json && !boneOut) {
        return usageError(io, kName, "--out, --json or --bone is required");
    }
    if (!out && (arguments->flag("separate") || (!boneOut && arguments->flag("ascii")))) {
        return usageError(io, kName,
                          std::string("--") + (arguments->flag("separate") ? "separate" : "ascii") +
                              " needs --out");
    }
    auto input = loadPlanInput(*planPath, io.err, io.progress);
    if (!input) {
        return commandError(io, kName, ExitBadInput, input.error());
    }
    std::vector<ExportPlate> plates;
    for (const PlannedPlate& planned : input->plan.plates) {
        plates.push_back({planned, nullptr});
    }
    std::optional<ExportOptions> stl;
    std::vector<std::filesystem::path> outputs;
    if (out) {
        stl = ExportOptions{*out, arguments->flag("separate"),
                            arguments->flag("ascii") ? StlFormat::Ascii : StlFormat::Binary};
        outputs = exportPaths(plates, *stl);
    }
    if (json && *json != "-") {
        outputs.push_back(*json);
    }
    if (boneOut) {
        outputs.push_back(*boneOut);
    }
    if (Status checked = checkNotBone(outputs, input->bone.source); !checked) {
        return commandError(io, kName, ExitBadInput, checked.error());
    }
    // Each plate is written as soon as it is built, while the next ones are
    // built; the plates are kept only for the JSON report, which has the fit.
    std::optional<PlatesWriter> writer;
    if (stl) {
        writer.emplace(*stl);
    }
    std::vector<BuiltPlate> built;
    const Status streamed = buildPlatesInOrder(
        *input->bone.surface, input->catalog, plates, input->fractures,
        json ? PlateParts::ShellAndFit : PlateParts::ShellOnly,
        [&](BuiltPlate&& plate) {
            if (writer) {
                if (Status status = writer->add(plate); !status) {
                    return status;
                }
            }
            if (json) {
                built.push_back(std::move(plate));
            }
            return Status(Done{});
        },
        input->fragmentOf, io.progress);
    if (!streamed) {
        return commandError(io, kName, ExitBadInput, streamed.error());
    }
    ExportResult exported;
    if (writer) {
        auto written = writer->finish();
        if (!written) {
            return commandError(io, kName, ExitBadInput, written.error());
        }
        exported = std::move(*written);
        printWritten(exported, *stl, io);
    } else {
        exported.failed = failedPlates(built);
    }
    for (const PlateExportFailure& failure : exported.failed) {
        io.err << "platefit export: " << failure.describe() << '\n';
    }
    if (json) {
        if (Status status = writeJsonOutput(*json, platesReport(built), io); !status) {
            return commandError(io, kName, ExitBadInput, status.error());
        }
    }
    if (boneOut) {
        const TriMesh& bone = input->bone.mesh();
        if (Status written =
                writeStl(*boneOut, bone, arguments->flag("ascii") ? StlFormat::Ascii : StlFormat::Binary);
            !written) {
            return commandError(io, kName, ExitBadInput, written.error());
        }
        io.out << "wrote " << *boneOut << " (the bone, " << bone.triangles.size() << " triangles, "
               << input->plan.fragments.size()
               << (input->plan.fragments.size() == 1 ? " fragment moved)\n" : " fragments moved)\n");
    }
    if (!exported.failed.empty()) {
        return commandError(io, kName, ExitPlacementFailed,
                            std::to_string(exported.failed.size()) + " of " + std::to_string(plates.size()) +
                                " plates could not be built");
    }
    return ExitOk;
}

} // namespace platefit
