// The viewer's exports from a snapshot of the plan (see plan_export.h), and
// what the status line says of them.
#include "app/model/plan_export.h"

#include <exception>
#include <new>

#include "core/file_io.h"
#include "core/thread_priority.h"

namespace platefit {

Expected<ExportResult> exportPlanPlates(const PlanExport& plan, const ExportOptions& options,
                                        Progress* progress)
{
    if (plan.plates.empty()) {
        return fail("no plates to export: place a plate first");
    }
    return exportPlates(plan.bone, *plan.catalog, plan.plates, options, *plan.fractures, progress);
}

TemplatesExport exportPlanTemplates(const PlanExport& plan, const std::filesystem::path& out,
                                    Progress* progress)
{
    if (!plan.bone.surface) {
        return {ExitBadInput, "no bone to make a template of: open one first", {}, {}};
    }
    std::vector<PlannedPlate> plates;
    for (const ExportPlate& plate : plan.plates) {
        plates.push_back(plate.planned);
    }
    return exportTemplates(plan.bone, *plan.catalog, plates, *plan.fractures, TemplateOptions{}, out, false,
                           progress);
}

namespace {

ExportReport platesReport(const Expected<ExportResult>& exported, const ExportOptions& options)
{
    if (!exported) {
        return {exported.error(), true};
    }
    const std::size_t count = exported->platesWritten;
    const auto& written = exported->written;
    std::string message =
        count == 0 ? std::string("no plate could be built")
                   : "exported " + std::to_string(count) + (count == 1 ? " plate to " : " plates to ") +
                         (written.size() == 1
                              ? written.front().string()
                              : std::to_string(written.size()) + " files beside " + options.out.string());
    for (const PlateExportFailure& failure : exported->failed) {
        message += "; " + failure.describe();
    }
    return {message, !exported->failed.empty()};
}

ExportReport templatesReport(const TemplatesExport& made)
{
    if (!made.ok()) {
        return {"no template written: " + made.problem, true};
    }
    const std::size_t count = made.templates.size();
    return {"exported " + std::to_string(count) + (count == 1 ? " template to " : " templates to ") +
                made.written.front().string(),
            false};
}

} // namespace

ExportReport runExportJob(const ExportJob& job, Progress& progress)
{
    lowerThreadPriority(); // the window's frames first (the plates' build threads inherit it)
    try {
        if (job.kind == ExportJob::Kind::Plates) {
            return platesReport(exportPlanPlates(job.plan, job.options, &progress), job.options);
        }
        return templatesReport(exportPlanTemplates(job.plan, job.options.out, &progress));
    } catch (const std::bad_alloc&) {
        return {"not enough memory to export to " + quotedPath(job.options.out), true};
    } catch (const std::exception& error) {
        return {"nothing exported to " + quotedPath(job.options.out) + ": " + error.what(), true};
    }
}

} // namespace platefit
