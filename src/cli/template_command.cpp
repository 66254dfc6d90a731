// `platefit template`: the bone under a plan's kept plates as printable
// bending templates, one closed shell per group of plates whose regions touch.
#include <algorithm>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "cli/cli.h"
#include "cli/commands.h"
#include "cli/plan_input.h"
#include "planning/template/plan_templates.h"

namespace platefit {

std::string_view templateUsage()
{
    return R"(usage: platefit template --plan PLAN.json --out TEMPLATE.stl [--margin MM] [--base MM]
                         [--holes] [--separate]

Builds the kept plates of the plan on its bone and writes bending templates:
printable models of the bone under the plates, not of the whole skull, to bend
a stock plate on by hand.

  --plan PLAN.json  the plan; its surface path is taken relative to the plan's folder
  --out FILE.stl    every template in one binary STL, in the plan's LPS coordinates
  --margin MM       the bone within this of each plate's footprint (1 to 30; default 6)
  --base MM         the flat base this far below the template's lowest point
                    (1 to 50; default 3)
  --holes           a pilot hole 1.5 mm across along each screw's axis, through the
                    template from its top to its base, to mark the drill points; where
                    the axis would leave through the side, meet another hole, or is
                    more than 60 degrees from the base's normal, blind: up to 6 mm deep
                    along the axis (at least 1.5), still marking the point and the
                    direction (the summary names each blind hole, its depth and why)
  --separate        one file per template instead: --out T.stl gives T_1.stl, T_2.stl, ...

A template's top is the bone surface itself, cut along the margin; each plate's
outline is a rim 0.4 mm high and 0.6 mm wide on it, so the plate sits where it
was planned. Walls go straight down from the top's outline to a flat base
parallel to the top's mean plane. Plates whose regions touch share one
template, unless the bone under them all would fall in pieces on one flat
base: then each has its own (they overlap; --separate writes them apart).
Holes in the bone inside a region are closed over. A template's side wall
carries the numbers of its plates in the plan ("1-2"), engraved 0.5 mm deep
in seven-segment strokes, where a stretch of it is long, tall and straight
enough and the label does not cross the template (the summary says when it
is left out, and why).

exit codes: 0 ok, 2 usage, 3 unreadable plan or surface, a plan with no kept
            plate, or unwritable output, 4 a plate or template could not be built
)";
}

namespace {

constexpr std::string_view kName = "template";

std::string describe(const BendingTemplate& made)
{
    std::ostringstream text;
    text << platesNamed(made.plates) << ": " << made.solid.mesh.triangles.size() << " triangles";
    if (!made.solid.pilotHoles.empty()) {
        const auto blind = std::count_if(made.solid.pilotHoles.begin(), made.solid.pilotHoles.end(),
                                         [](const PilotHoleWall& wall) { return wall.blindDepthMm > 0.0f; });
        text << ", " << made.solid.pilotHoles.size() << " pilot holes ("
             << made.solid.pilotHoles.size() - std::size_t(blind) << " through, " << blind << " blind)";
    }
    if (!made.apartFrom.empty()) {
        text << ", apart from " << platesNamed(made.apartFrom)
             << " (the bone under them all would fall in pieces on one flat base; the templates overlap)";
    }
    text << (made.solid.label ? ", labelled " + made.solid.label->text
             : made.labelCrossedSolid
                 ? ", unlabelled: its label would cross another part of the template"
                 : ", unlabelled: no stretch of its wall is long, tall and straight enough");
    return text.str();
}

} // namespace

int runTemplate(std::span<const std::string> words, CliStreams& io)
{
    const auto arguments =
        parsePlanAndOut(words, {{"margin", true}, {"base", true}, {"holes", false}, {"separate", false}});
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
    auto input = loadPlanInput(arguments->plan, io.err, io.progress);
    if (!input) {
        return commandError(io, kName, ExitBadInput, input.error());
    }
    const auto made = exportTemplates(input->bone, input->catalog, input->plan.plates, input->fractures,
                                      TemplateOptions{*margin, *base, arguments->arguments.flag("holes")},
                                      arguments->out, separate, io.progress);
    if (!made.ok()) {
        return commandError(io, kName, made.code, "plan '" + arguments->plan + "': " + made.problem);
    }
    for (std::size_t i = 0; i < made.templates.size(); ++i) {
        io.out << "template " << i + 1 << " (" << describe(made.templates[i]) << ")\n";
        std::vector<const PilotHoleWall*> blind; // by plate and hole
        for (const PilotHoleWall& wall : made.templates[i].solid.pilotHoles) {
            if (wall.blindDepthMm > 0.0f) {
                blind.push_back(&wall);
            }
        }
        std::sort(blind.begin(), blind.end(), [](const PilotHoleWall* a, const PilotHoleWall* b) {
            return std::pair{a->hole.plate, a->hole.hole} < std::pair{b->hole.plate, b->hole.hole};
        });
        for (const PilotHoleWall* wall : blind) {
            io.out << "  " << wall->described() << '\n';
        }
    }
    for (const auto& path : made.written) {
        io.out << "wrote " << path.string() << '\n';
    }
    return ExitOk;
}

} // namespace platefit
