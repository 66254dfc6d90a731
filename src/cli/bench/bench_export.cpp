// Export rows of the benchmark (see bench_export.h).
#include "cli/bench/detail/bench_export.h"

#include <span>
#include <sstream>
#include <string>

#include "cli/commands.h"
#include "core/stopwatch.h"
#include "planning/pipeline/exit_codes.h"
#include "planning/pipeline/export_plates.h"
#include "planning/plan/plan.h"

namespace platefit {

namespace {

// A whole subcommand run `runs` times, each run's time added to row; the first
// failure stops it.
Status timeCommand(int (*command)(std::span<const std::string>, CliStreams&),
                   const std::vector<std::string>& words, int runs, const std::string& row, Timings& timings)
{
    for (int run = 0; run < runs; ++run) {
        std::ostringstream said, complained;
        CliStreams io{said, complained};
        const Stopwatch clock;
        const int code = command(words, io);
        const double ms = clock.elapsedMs();
        if (code != ExitOk) {
            return fail("the benchmark's \"" + row + "\" failed: " + complained.str());
        }
        timings.add(row, ms); // only a run that did the whole work
    }
    return Done{};
}

} // namespace

Plan benchPlan(const SurfaceSource& source, const PlateSpec& plate, const std::vector<Placement>& placements,
               int count)
{
    Plan plan;
    recordSurfaceSource(plan, source, "");
    plan.meshPath = std::filesystem::absolute(source.path);
    for (int i = 0; i < count; ++i) {
        const Placement& at = placements[std::size_t(i) % placements.size()];
        PlannedPlate planned;
        planned.id = plate.id;
        planned.centre = at.centre;
        planned.direction = directionFromAngle(at.normal, float(i % 7) * 2.0f);
        planned.kept = true;
        plan.plates.push_back(planned);
    }
    return plan;
}

Status benchExport(const SurfaceSource& source, const Surface& surface, const Catalog& catalog,
                   const PlateSpec& plate, const std::vector<Placement>& placements, int runs,
                   Timings& timings)
{
    std::vector<ExportPlate> shells;
    for (const PlannedPlate& planned : benchPlan(source, plate, placements, manyPlates).plates) {
        shells.push_back({planned, nullptr});
    }
    for (int run = 0; run < runs; ++run) {
        const Stopwatch clock;
        const std::vector<BuiltPlate> built =
            buildPlates(surface, catalog, shells, {}, PlateParts::ShellOnly);
        timings.add(shellsManyRow, clock.elapsedMs());
        if (const auto failed = failedPlates(built); !failed.empty()) {
            return fail("the benchmark's " + failed.front().describe());
        }
    }
    const TemporaryFile out("plates.stl");
    for (const auto& [count, row] : {std::pair{1, exportOneRow}, std::pair{manyPlates, exportManyRow}}) {
        const TemporaryFile planFile("plan_" + std::to_string(count) + ".json");
        if (Status saved = savePlan(benchPlan(source, plate, placements, count), planFile.path()); !saved) {
            return saved;
        }
        const std::vector<std::string> words{"--plan", planFile.path().string(), "--out",
                                             out.path().string()};
        if (Status timed = timeCommand(runExport, words, runs, row, timings); !timed) {
            return timed;
        }
    }
    return Done{};
}

Status benchTemplate(const SurfaceSource& source, const PlateSpec& plate,
                     const std::vector<Placement>& placements, int runs, Timings& timings)
{
    const TemporaryFile planFile("plan_template.json");
    if (Status saved = savePlan(benchPlan(source, plate, placements, templatePlates), planFile.path());
        !saved) {
        return saved;
    }
    const TemporaryFile out("template.stl");
    const std::vector<std::string> words{"--plan", planFile.path().string(), "--out", out.path().string()};
    return timeCommand(runTemplate, words, runs, templateRow, timings);
}

} // namespace platefit
