// `platefit template`: the bone under a plan's kept plates as printable
// bending templates, one closed shell per group of plates whose regions touch.
#include <sstream>
#include <string>
#include <vector>

#include "cli/cli.h"
#include "cli/commands.h"
#include "cli/plan_input.h"
#include "planning/pipeline/export_plates.h"
#include "planning/template/template_files.h"

namespace platefit {

std::string_view templateUsage()
{
    return R"(usage: platefit template --plan PLAN.json --out TEMPLATE.stl [--margin MM] [--base MM]
                         [--separate]

Builds the kept plates of the plan on its bone and writes bending templates:
printable models of the bone under the plates, not of the whole skull, to bend
a stock plate on by hand.

  --plan PLAN.json  the plan; its surface path is taken relative to the plan's folder
  --out FILE.stl    every template in one binary STL, in the plan's LPS coordinates
  --margin MM       the bone within this of each plate's footprint (1 to 30; default 6)
  --base MM         the flat base this far below the template's lowest point
                    (1 to 50; default 3)
  --separate        one file per template instead: --out T.stl gives T_1.stl, T_2.stl, ...

A template's top is the bone surface itself, cut along the margin; each plate's
outline is a rim 0.4 mm high and 0.6 mm wide on it, so the plate sits where it
was planned. Walls go straight down from the top's outline to a flat base
parallel to the top's mean plane. Plates whose regions touch share one
template. Holes in the bone inside a region are closed over.

exit codes: 0 ok, 2 usage, 3 unreadable plan or surface, a plan with no kept
            plate, or unwritable output, 4 a plate or template could not be built
)";
}

namespace {

constexpr std::string_view kName = "template";

std::string describe(const BendingTemplate& made)
{
    std::ostringstream text;
    text << (made.plates.size() == 1 ? "plate " : "plates ");
    for (std::size_t i = 0; i < made.plates.size(); ++i) {
        text << (i == 0 ? "" : ", ") << made.plates[i];
    }
    text << ": " << made.solid.mesh.triangles.size() << " triangles";
    return text.str();
}

} // namespace

int runTemplate(std::span<const std::string> words, CliStreams& io)
{
    const auto arguments = parsePlanAndOut(words, {{"margin", true}, {"base", true}, {"separate", false}});
    if (!arguments) {
        return usageError(io, kName, arguments.error());
    }
    const auto margin =
        arguments->arguments.number("margin", TemplateOptions{}.marginMm, limits::kTemplateMarginMm);
    const auto base = arguments->arguments.number("base", TemplateOptions{}.baseMm, limits::kTemplateBaseMm);
    if (!margin || !base) {
        return usageError(io, kName, !margin ? margin.error() : base.error());
    }
    const bool separate = arguments->arguments.flag("separate");
    auto input = loadPlanInput(arguments->plan, io.err);
    if (!input) {
        return commandError(io, kName, ExitBadInput, input.error());
    }
    std::vector<ExportPlate> kept;
    std::vector<std::size_t> numbers; // each kept plate's number in the plan
    for (std::size_t i = 0; i < input->plan.plates.size(); ++i) {
        if (input->plan.plates[i].kept) {
            kept.push_back({input->plan.plates[i], nullptr});
            numbers.push_back(i + 1);
        }
    }
    if (kept.empty()) {
        return commandError(io, kName, ExitBadInput,
                            "plan '" + arguments->plan + "' has no kept plate to make a template of");
    }
    const std::filesystem::path out = arguments->out;
    if (Status checked = checkNotBone(templatePaths(out, kept.size(), separate), input->bone.source);
        !checked) {
        return commandError(io, kName, ExitBadInput, checked.error());
    }
    const std::vector<BuiltPlate> built =
        buildPlates(*input->bone.surface, input->catalog, kept, input->fractures, PlateParts::ShellOnly);
    std::vector<TemplatePlate> plates;
    for (const BuiltPlate& plate : built) {
        const std::size_t number = numbers[plate.number - 1];
        if (!plate.ok()) {
            return commandError(
                io, kName, ExitPlacementFailed,
                PlateExportFailure{number, plate.planned.id, plate.geometry->problem}.describe());
        }
        plates.push_back({number, input->catalog.find(plate.planned.id), &*plate.geometry->implant});
    }
    const auto templates = buildTemplates(*input->bone.surface, plates, TemplateOptions{*margin, *base});
    if (!templates) {
        return commandError(io, kName, ExitPlacementFailed, templates.error());
    }
    const auto written = writeTemplates(*templates, out, separate);
    if (!written) {
        return commandError(io, kName, ExitBadInput, written.error());
    }
    for (std::size_t i = 0; i < templates->size(); ++i) {
        io.out << "template " << i + 1 << " (" << describe((*templates)[i]) << ")\n";
    }
    for (const auto& path : *written) {
        io.out << "wrote " << path.string() << '\n';
    }
    return ExitOk;
}

} // namespace platefit
