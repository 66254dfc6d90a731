// The viewer's exports (the plates; the kept plates' bending template) from a
// snapshot of the plan: what they read copied, or shared read-only, so that an
// export runs on a worker of its own (ExportWorker) while the window draws and
// the plan is edited; the file written is the plan as it was when asked for.
#pragma once

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "app/model/latest_task.h"
#include "planning/bone/bone.h"
#include "planning/catalog/catalog.h"
#include "planning/pipeline/export_plates.h"
#include "planning/plate/fracture.h"
#include "planning/template/plan_templates.h"

namespace platefit {

struct PlanExport {
    Bone bone; // as planned on (its surface shared)
    std::shared_ptr<const Catalog> catalog;
    // The placed plates, kept first (the saved plan's order), each with the
    // worker's shell when it is built for exactly this entry.
    std::vector<ExportPlate> plates;
    std::shared_ptr<const std::vector<FractureLine>> fractures; // the plan's lines traced on the bone
};

// All plates to one STL, or one file per plate next to it (named by
// separatePlatePath); a plate that cannot be built is left out and named.
// progress hears "plates" and the fraction of them written.
Expected<ExportResult> exportPlanPlates(const PlanExport& plan, const ExportOptions& options,
                                        Progress* progress = nullptr);

// The bending templates of the kept plates, as `platefit template` makes them
// from the plan saved now (its defaults: margin 6 mm, base 3 mm), written to
// out; nothing is written when one is refused.
TemplatesExport exportPlanTemplates(const PlanExport& plan, const std::filesystem::path& out,
                                    Progress* progress = nullptr);

// An export as the viewer's Export and Export template ask for it.
struct ExportJob {
    enum class Kind { Plates, Templates };
    Kind kind = Kind::Plates;
    PlanExport plan;
    ExportOptions options; // Templates: only out
};

// What the status line says of an export once it is done.
struct ExportReport {
    std::string message; // "exported 2 plates to plates.stl", or why not
    bool error = false;
};

// Runs job (at a lower priority than the window's); never throws: running
// out of memory, or any other failure, is the report's message, and the old
// file stays (see AtomicFileWriter).
ExportReport runExportJob(const ExportJob& job, Progress& progress);

using ExportWorker = LatestTask<ExportJob, ExportReport>;

} // namespace platefit
