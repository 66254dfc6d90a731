// `platefit report`: the plan's plates built once each on the plan's bone
// (planning/plate_pipeline.h, as export builds them), their numbers from the
// plate report (planning/plate_report.h) and a picture of each, written as
// Markdown, HTML or PDF (report_output.h).
#include "report/report_command.h"

#include <chrono>
#include <ctime>

#include "cli/plan_input.h"
#include "core/version.h"
#include "planning/fragments/fragments.h"
#include "planning/pipeline/exit_codes.h"
#include "planning/pipeline/export_plates.h"
#include "planning/pipeline/plate_report.h"
#include "report/detail/report_document.h"
#include "report/detail/report_output.h"
#include "report/detail/report_pdf.h"
#include "report/detail/report_pictures.h"

namespace platefit {

std::string_view reportUsage()
{
    return R"(usage: platefit report --plan PLAN.json --out REPORT.md|REPORT.html|REPORT.pdf

Builds every plate of the plan on the plan's bone, as export does, and writes a
report a surgeon can read: per plate its article, position, angle, verdict
with its reasons, gaps, bends per bridge and holes with their screws; the bone
and how it was read; the date and platefit's version; and a picture of each
plate on its bone. The name's extension chooses the format:
  .md    Markdown, the pictures beside it: REPORT_1_M-4322.png, ...
  .html  one self-contained page (pictures and style inside it) that prints
         on A4 pages, each plate on a page of its own
  .pdf   that page printed to PDF by headless Chromium: needs Debian's
         chromium-headless-shell on PATH

Pictures are drawn with no display (EGL on Mesa's surfaceless platform). When
no such context can be made, the report is written without them, says why,
and the exit code is still 0 (a warning on stderr).

  --plan PLAN.json  the plan; its surface path is taken relative to the plan's folder
  --out REPORT      the report: .md, .html or .pdf

A plate that cannot be built is named in the report with why; the others are
still reported, and the exit code is 4.

exit codes: 0 ok, 2 usage (an --out that is not .md, .html or .pdf), 3 unreadable
            plan or surface, unwritable output, or a PDF that cannot be printed
            (chromium-headless-shell absent or failing), 4 some plate could not be built
)";
}

Subcommand reportSubcommand()
{
    return {"report", "write a surgeon's report of a plan (Markdown, HTML or PDF, a picture per plate)",
            reportUsage, runReport};
}

namespace {

constexpr std::string_view kName = "report";

std::string localTimeNow()
{
    const std::time_t now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
    std::tm local{};
    localtime_r(&now, &local);
    char text[64];
    std::strftime(text, sizeof text, "%Y-%m-%d %H:%M %Z", &local);
    return text;
}

ReportBone describeBone(const Plan& plan, const Bone& bone)
{
    ReportBone described;
    described.source = bone.source;
    described.triangles = bone.mesh().triangles.size();
    described.notes = bone.report.notes;
    described.warnings = bone.report.warnings;
    described.hashKnown = !plan.meshHash.empty() && !bone.hash.empty();
    described.changed = boneChangedWarning(plan, bone).has_value();
    return described;
}

// Each plate built once with its fit, as export builds them, and its report's
// numbers in the document.
// The plan's moved fragments: the bone is reduced already, so each one's
// centre as scanned is its centre now, moved back.
std::vector<ReportFragment> movedFragments(const PlanInput& input)
{
    std::vector<ReportFragment> listed;
    if (input.plan.fragments.empty()) {
        return listed;
    }
    for (const FragmentPose& pose : input.plan.fragments) {
        const glm::dvec3 scanned = inverse(pose.motion).apply(input.fragments.at(pose.number - 1).centre);
        listed.push_back({pose.number, pose.triangles, shiftOf(pose.motion, scanned),
                          rotationDegrees(pose.motion), pose.alignedRmsMm});
    }
    return listed;
}

std::vector<BuiltPlate> buildReportPlates(const PlanInput& input, ReportDocument& document,
                                          Progress* progress)
{
    std::vector<ExportPlate> plates;
    for (const PlannedPlate& planned : input.plan.plates) {
        plates.push_back({planned, nullptr});
    }
    const Catalog& catalog = input.catalog;
    std::vector<BuiltPlate> built = buildPlates(*input.bone.surface, catalog, plates, input.fractures,
                                                PlateParts::ShellAndFit, input.fragmentOf, progress);
    for (const BuiltPlate& plate : built) {
        document.plates.push_back({plate.number, plate.planned, plateReport(plate.planned, *plate.geometry),
                                   catalog.find(plate.planned.id), std::nullopt});
    }
    return built;
}

// The pictures of the plates that were built, in the document.
void addPictures(const Bone& bone, const std::vector<BuiltPlate>& built, ReportDocument& document,
                 CliStreams& io)
{
    std::vector<PictureJob> jobs;
    std::vector<std::size_t> plateOf;
    for (std::size_t i = 0; i < built.size(); ++i) {
        if (built[i].ok()) {
            jobs.push_back({built[i].number, built[i].planned.id, built[i].geometry.get()});
            plateOf.push_back(i);
        }
    }
    PicturesDrawn drawn = drawPictures(bone.mesh(), jobs, {}, io.progress);
    for (std::size_t j = 0; j < jobs.size(); ++j) {
        if (drawn.png[j]) {
            document.plates[plateOf[j]].picture = ReportPicture{std::move(*drawn.png[j]), {}};
        }
    }
    for (const std::string& warning : drawn.warnings) {
        io.err << "warning: " << warning << '\n';
        document.warnings.push_back(warning);
    }
}

} // namespace

int runReport(std::span<const std::string> words, CliStreams& io)
{
    const auto parsed = parsePlanAndOut(words, {});
    if (!parsed) {
        return usageError(io, kName, parsed.error());
    }
    // The format, and for a PDF its printer, before any plate is built.
    auto format = reportFormatOf(parsed->out);
    if (!format) {
        return usageError(io, kName, format.error());
    }
    ReportTarget target{parsed->out, *format, {}};
    if (target.format == ReportFormat::Pdf) {
        auto printer = findPdfPrinter();
        if (!printer) {
            return commandError(io, kName, ExitBadInput, printer.error());
        }
        target.printer = *printer;
    }
    auto input = loadPlanInput(parsed->plan, io.err, io.progress);
    if (!input) {
        return commandError(io, kName, ExitBadInput, input.error());
    }
    const Plan& plan = input->plan;
    ReportDocument document{parsed->plan,
                            localTimeNow(),
                            std::string(platefitVersion()),
                            describeBone(plan, input->bone),
                            input->warnings,
                            {},
                            std::string(PlatePictures::legend()),
                            input->fractures,
                            movedFragments(*input)};
    const std::vector<BuiltPlate> built = buildReportPlates(*input, document, io.progress);
    const std::vector<PlateExportFailure> failed = failedPlates(built);
    for (const PlateExportFailure& failure : failed) {
        io.err << "platefit report: " << failure.describe() << '\n';
    }
    addPictures(input->bone, built, document, io);
    if (Status written = writeReport(document, target); !written) {
        return commandError(io, kName, ExitBadInput, written.error());
    }
    std::size_t pictures = 0;
    for (const ReportPlate& plate : document.plates) {
        pictures += plate.picture.has_value();
    }
    io.out << "wrote " << target.out.string() << " (" << plan.plates.size()
           << (plan.plates.size() == 1 ? " plate, " : " plates, ") << pictures
           << (pictures == 1 ? " picture" : " pictures") << ")\n";
    if (!failed.empty()) {
        return commandError(io, kName, ExitPlacementFailed,
                            std::to_string(failed.size()) + " of " + std::to_string(plan.plates.size()) +
                                " plates could not be built");
    }
    return ExitOk;
}

} // namespace platefit
