// The viewer's Export in the background, without a window: the export worker
// reports the plates written up to 1, writes the file `platefit export` writes
// from the plan saved at the same moment, byte for byte, exports the plan as
// it was asked for though it is edited meanwhile, and says a failure.
#include <doctest/doctest.h>

#include <algorithm>
#include <sstream>
#include <string>
#include <vector>

#include "app/model/plan_export.h"
#include "app_fixtures.h"
#include "cli/commands.h"
#include "core/file_io.h"
#include "support/recorded_progress.h"
#include "support/test_files.h"

namespace platefit {
namespace {

using test::RecordedProgress;

// Three placed plates on the flat bone: two kept and the current one.
void threePlates(AppState& state, const std::filesystem::path& folder)
{
    test::planOnPlane(state, folder);
    REQUIRE(state.keep());
    REQUIRE(state.placeAt({10.0f, -30.0f, 0.0f}).ok());
    REQUIRE(state.placedPlates().size() == 3);
}

std::string bytesOf(const std::filesystem::path& path)
{
    auto text = readWholeFile(path);
    REQUIRE_MESSAGE(text.ok(), text.error());
    return *text;
}

// What `platefit export --plan PLAN --out OUT` writes.
std::string cliExport(const std::filesystem::path& plan, const std::filesystem::path& out)
{
    std::ostringstream said, err;
    CliStreams io{said, err};
    const std::vector<std::string> words{"export", "--plan", plan.string(), "--out", out.string()};
    REQUIRE_MESSAGE(runCommand(words, io) == ExitOk, err.str());
    return bytesOf(out);
}

} // namespace

TEST_CASE("an export of many plates reports the plates written, in order, up to 1")
{
    const auto folder = test::scratchDir("plan_export_progress");
    AppState state(test::builtinCatalog());
    threePlates(state, folder);
    RecordedProgress progress;
    const ExportReport report = runExportJob(
        ExportJob{ExportJob::Kind::Plates, state.planExport(), {folder / "plates.stl"}}, progress);
    CHECK_FALSE(report.error);
    CHECK(report.message == "exported 3 plates to " + (folder / "plates.stl").string());
    REQUIRE(progress.fractions.size() >= 4); // before each of the three plates is written, and at the end
    for (std::size_t i = 1; i < progress.fractions.size(); ++i) {
        CHECK(progress.fractions[i] >= progress.fractions[i - 1]);
    }
    CHECK(progress.fractions.front() < 1.0);
    CHECK(progress.fractions.back() == 1.0);
    for (const std::string& stage : progress.stages) {
        CHECK(stage == "plates");
    }
}

TEST_CASE("the export worker writes what platefit export writes, from the plan as it was when asked for")
{
    const auto folder = test::scratchDir("plan_export_worker");
    AppState state(test::builtinCatalog());
    threePlates(state, folder);
    const auto plan = folder / "plan.json";
    REQUIRE(state.savePlan(plan).ok());

    ExportWorker exports(runExportJob);
    const auto viewerFile = folder / "viewer_plates.stl";
    exports.start(ExportJob{ExportJob::Kind::Plates, state.planExport(), {viewerFile}});
    REQUIRE(exports.outstanding());
    // Edited while it runs: a plate gone, the current one moved. The export is of the plan before.
    state.removeKept(0);
    REQUIRE(state.placeAt({-30.0f, 30.0f, 0.0f}).ok());
    exports.waitIdle();
    const std::optional<TaskProgress::Reading> reached = exports.progress();
    REQUIRE(reached.has_value());
    CHECK(reached->stage == "plates");
    CHECK(reached->fraction == 1.0);
    const std::optional<ExportReport> report = exports.poll();
    REQUIRE(report.has_value());
    CHECK_FALSE(report->error);
    CHECK(report->message == "exported 3 plates to " + viewerFile.string());
    CHECK_FALSE(exports.outstanding());
    CHECK_FALSE(exports.poll().has_value()); // once

    const std::string bytes = bytesOf(viewerFile);
    CHECK(bytes.size() > 84);
    CHECK(bytes == cliExport(plan, folder / "cli_plates.stl"));
}

TEST_CASE("plates the worker built already are exported as platefit export builds them")
{
    const auto folder = test::scratchDir("plan_export_built");
    AppState state(test::builtinCatalog());
    threePlates(state, folder);
    test::buildAll(state, true);
    const auto plan = folder / "plan.json";
    REQUIRE(state.savePlan(plan).ok());
    RecordedProgress progress;
    const auto viewerFile = folder / "viewer_plates.stl";
    const ExportReport report =
        runExportJob(ExportJob{ExportJob::Kind::Plates, state.planExport(), {viewerFile}}, progress);
    REQUIRE_MESSAGE(!report.error, report.message);
    CHECK(bytesOf(viewerFile) == cliExport(plan, folder / "cli_plates.stl"));
}

TEST_CASE("an export that cannot be written is an error naming the file; nothing is written")
{
    const auto folder = test::scratchDir("plan_export_refused");
    AppState state(test::builtinCatalog());
    threePlates(state, folder);
    const std::string boneBefore = bytesOf(state.bone().source.path);
    ExportWorker exports(runExportJob);
    // Over the bone's own file: refused before anything is built.
    exports.start(ExportJob{ExportJob::Kind::Plates, state.planExport(), {state.bone().source.path}});
    exports.waitIdle();
    const std::optional<ExportReport> report = exports.poll();
    REQUIRE(report.has_value());
    CHECK(report->error);
    CHECK(report->message.find("plane.stl") != std::string::npos);
    CHECK(bytesOf(state.bone().source.path) == boneBefore);

    // No plates: said at once.
    AppState empty(test::builtinCatalog());
    RecordedProgress progress;
    const ExportReport none =
        runExportJob(ExportJob{ExportJob::Kind::Plates, empty.planExport(), {folder / "none.stl"}}, progress);
    CHECK(none.error);
    CHECK(none.message == "no plates to export: place a plate first");
    CHECK_FALSE(std::filesystem::exists(folder / "none.stl"));
}

TEST_CASE("a template export reports its plates built, then its templates made, each up to 1")
{
    const auto folder = test::scratchDir("plan_export_template_progress");
    AppState state(test::builtinCatalog());
    threePlates(state, folder); // two kept: their templates
    RecordedProgress progress;
    const TemplatesExport made = exportPlanTemplates(state.planExport(), folder / "templates.stl", &progress);
    REQUIRE_MESSAGE(made.ok(), made.problem);
    REQUIRE(!made.templates.empty());
    const auto firstTemplate = std::find(progress.stages.begin(), progress.stages.end(), "templates");
    REQUIRE(firstTemplate != progress.stages.end());
    const std::size_t split = std::size_t(firstTemplate - progress.stages.begin());
    REQUIRE(split >= 1); // the plates came first
    for (std::size_t i = 0; i < progress.stages.size(); ++i) {
        CHECK(progress.stages[i] == (i < split ? "plates" : "templates"));
        if (i > 0 && i != split) {
            CHECK(progress.fractions[i] >= progress.fractions[i - 1]);
        }
    }
    CHECK(progress.fractions[split - 1] == 1.0); // the plates' stage finished
    CHECK(progress.fractions[split] == 0.0);     // the first template about to be made
    CHECK(progress.stages.size() - split >= 2);  // one before each group of plates, then the end
    CHECK(progress.fractions.back() == 1.0);
}

TEST_CASE("the export worker's template is the one Export template writes")
{
    const auto folder = test::scratchDir("plan_export_template");
    AppState state(test::builtinCatalog());
    test::planOnPlane(state, folder); // one kept plate: one template
    const auto direct = folder / "direct_template.stl";
    REQUIRE(exportPlanTemplates(state.planExport(), direct).ok());
    ExportWorker exports(runExportJob);
    const auto viewerFile = folder / "viewer_template.stl";
    exports.start(ExportJob{ExportJob::Kind::Templates, state.planExport(), {viewerFile}});
    exports.waitIdle();
    const std::optional<ExportReport> report = exports.poll();
    REQUIRE(report.has_value());
    CHECK_FALSE(report->error);
    CHECK(report->message == "exported 1 template to " + viewerFile.string());
    CHECK(bytesOf(viewerFile) == bytesOf(direct));
}

} // namespace platefit
