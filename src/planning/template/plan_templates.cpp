// A plan's bending templates written (see plan_templates.h).
#include "planning/template/plan_templates.h"

#include "planning/pipeline/export_plates.h"
#include "planning/template/template_files.h"

namespace platefit {

TemplatesExport exportTemplates(const Bone& bone, const Catalog& catalog,
                                const std::vector<PlannedPlate>& plates,
                                const std::vector<FractureLine>& fractures, const TemplateOptions& options,
                                const std::filesystem::path& out, bool separate, Progress* progress)
{
    std::vector<ExportPlate> kept;
    std::vector<std::size_t> numbers; // each kept plate's number in the plan
    for (std::size_t i = 0; i < plates.size(); ++i) {
        if (plates[i].kept) {
            kept.push_back({plates[i], nullptr});
            numbers.push_back(i + 1);
        }
    }
    if (kept.empty()) {
        return {ExitBadInput, "the plan has no kept plate to make a template of", {}, {}};
    }
    if (Status checked = checkNotBone(templatePaths(out, kept.size(), separate), bone.source); !checked) {
        return {ExitBadInput, checked.error(), {}, {}};
    }
    const std::vector<BuiltPlate> built =
        buildPlates(*bone.surface, catalog, kept, fractures, PlateParts::ShellOnly, {}, progress);
    std::vector<TemplatePlate> templatePlates;
    for (const BuiltPlate& plate : built) {
        const std::size_t number = numbers[plate.number - 1];
        if (!plate.ok()) {
            return {ExitPlacementFailed,
                    PlateExportFailure{number, plate.planned.id, plate.geometry->problem}.describe(),
                    {},
                    {}};
        }
        templatePlates.push_back({number, catalog.find(plate.planned.id), &*plate.geometry->implant});
    }
    auto templates = buildTemplates(*bone.surface, templatePlates, options, progress);
    if (!templates) {
        return {ExitPlacementFailed, templates.error(), {}, {}};
    }
    auto written = writeTemplates(*templates, out, separate);
    if (!written) {
        return {ExitBadInput, written.error(), {}, {}};
    }
    return {ExitOk, {}, std::move(*templates), std::move(*written)};
}

} // namespace platefit
