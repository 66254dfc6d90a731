// `platefit bench`: medians of every step of the planning job on one surface,
// and the original tool's brute-force cascade on the same points to compare.
#include <algorithm>
#include <cctype>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <map>

#include "cli/arguments.h"
#include "cli/bench/detail/bench_export.h"
#include "cli/bench/detail/bench_fragments.h"
#include "cli/bench/detail/bench_loading.h"
#include "cli/bench/detail/bench_points.h"
#include "cli/bench/detail/bench_queries.h"
#include "cli/bench/detail/bench_support.h"
#include "cli/bench/detail/brute_force_baseline.h"
#include "cli/cli.h"
#include "cli/commands.h"
#include "cli/detail/input_surface.h"
#include "core/stopwatch.h"
#include "mesh/subdivide.h"
#include "planning/pipeline/plate_pipeline.h"
#include "planning/plate/plate_invariants.h"
#include "planning/plate/plate_path.h"
#include "planning/plate/shaped_implant.h"

namespace platefit {

std::string_view benchUsage()
{
    return R"(usage: platefit bench --mesh FILE [--scale S] [--ras] [--subdivide N [--keep-subdivided OUT.stl]]
                      [--runs K]

Times each step of the planning job on the bone surface in FILE and prints the
median of each, in ms:
  load (read, clean, weld, normals), weld alone, subdivide, BVH build,
  1024 picks (one by one, and in packets of 16) and closest points,
  baseline walk and cascade (longest plate), the original tool's brute-force
  cascade (every ray against every triangle near the centre, Möller–Trumbore,
  no BVH), implant build for each plate (the chain of rings and bent bars
  laid onto the bone; a shaped plate's layout laid run by run, and Y5's
  implant and fit together), the check of the longest plate's invariants (one closed
  shell without self-intersection, pitch, reach, bends and bar lengths), the
  fit of the longest plate (gap map, bends, the bone
  under each hole and its screw), export of the longest plate to a
  temporary binary STL, a read of the file's bytes (as cat does), and the
  whole `platefit export` of a plan of 1 plate and of 1000, and the shells of
  those 1000 built alone (no loading, no file), the whole `platefit template`
  of a plan of 4 plates; and the ratios: brute force /
  BVH, load / cat, export of 1000 plates / of 1 and / their shells alone.
Baselines and implants are measured at up to 8 fixed points of the surface
(rays from outside toward the centre of the bounding box along the 26 cube
directions; a point is used when the longest plate fits there).

  --mesh FILE     the bone surface (.stl or .obj, mm)
  --scale S       multiply the surface's coordinates by S
  --ras           the surface file is in RAS: mirrored in x and y to LPS
  --subdivide N   split every triangle into 4, N times (4^N as many triangles:
                  N = 2 makes the 100k-triangle skull 1.6 M), write the result to a
                  temporary STL and time loading and the BVH on that
  --keep-subdivided OUT.stl  write the subdivided surface there and keep it (for
                  the viewer's frame-time benchmark, bench/viewer_frames.sh)
  --runs K        repetitions of each measurement, default 10

exit codes: 0 ok, 2 usage, 3 unreadable input, 4 no point of the surface fits a plate
)";
}

namespace {

constexpr std::string_view kName = "bench";
constexpr std::size_t kMaxPoints = 8;
// The shaped plate whose implant and fit are timed together.
constexpr std::string_view kShapedFitted = "Y5";

struct PlateBenchFacts {
    double regionTriangles = 0.0;    // median, in the brute force's region of interest
    std::size_t cascadeComplete = 0; // points where the cascade covered the plate
};

// A shaped plate's implant (its layout laid run by run) and, for the one the
// issue names (Y5), its implant and fit together.
void benchShaped(const Surface& surface, const Catalog& catalog, const PlateSpec& plate,
                 const Placement& placement, int runs, Timings& timings)
{
    const std::vector<RingElement>* elements = catalog.layoutElements(plate);
    if (!elements) {
        return;
    }
    const ShapedRequest request{placement, 1.0f, catalog.path().maxSpan, {}};
    for (int run = 0; run < runs; ++run) {
        const Stopwatch both;
        const Expected<Implant> built = buildShapedImplant(plate, *elements, surface, request);
        if (!built) {
            return;
        }
        timings.add("implant " + plate.id, both.elapsedMs());
        if (plate.id == kShapedFitted) {
            measurePlateFit(surface, catalog, plate, *built, {});
            timings.add("implant + fit " + plate.id, both.elapsedMs());
        }
    }
}

PlateBenchFacts benchPlates(const Surface& surface, const Catalog& catalog,
                            const std::vector<Placement>& placements, int runs, Timings& timings)
{
    PlateBenchFacts facts;
    std::vector<double> regionTriangles;
    const PlateSpec& longest = longestPlate(catalog);
    const TemporaryFile exportFile("plate.stl");
    const std::string walkRow = "baseline walk " + longest.id;
    const std::string cascadeRow = "baseline cascade " + longest.id;
    const std::string bruteRow = "brute-force cascade " + longest.id;
    for (const Placement& placement : placements) {
        BaselineRequest request;
        request.placement = placement;
        request.halfLength = baselineHalfLength(longest);
        for (int run = 0; run < runs; ++run) {
            const Stopwatch walk;
            computeBaseline(surface, request);
            timings.add(walkRow, walk.elapsedMs());
        }
        request.method = BaselineMethod::Cascade;
        for (int run = 0; run < runs; ++run) {
            const Stopwatch cascade;
            const Baseline baseline = computeBaseline(surface, request);
            timings.add(cascadeRow, cascade.elapsedMs());
            facts.cascadeComplete += run == 0 && baseline.complete() ? 1 : 0;
        }
        for (int run = 0; run < runs; ++run) {
            const Stopwatch brute;
            const auto result =
                bruteForceCascade(surface.mesh(), placement, request.halfLength, request.accuracy);
            timings.add(bruteRow, brute.elapsedMs());
            regionTriangles.push_back(static_cast<double>(result.regionTriangles));
        }
        for (const PlateSpec& plate : catalog.plates()) {
            if (!plate.straight()) {
                benchShaped(surface, catalog, plate, placement, runs, timings);
                continue;
            }
            // The plate's own baseline, as the pipeline traces it (spans, centreline).
            PlannedPlate planned;
            planned.id = plate.id;
            const Baseline baseline =
                computeBaseline(surface, baselineRequestFor(catalog, plate, placement, planned));
            for (int run = 0; run < runs && baseline.complete(); ++run) {
                const Stopwatch implant;
                const auto built = buildImplant(plate, catalog.rings(), baseline, surface);
                timings.add("implant " + plate.id, implant.elapsedMs());
                if (built && &plate == &longest) {
                    const Stopwatch invariants;
                    checkPlateInvariants(plate, *built, &catalog.rings());
                    timings.add("invariants " + plate.id, invariants.elapsedMs());
                    const Stopwatch fit;
                    measurePlateFit(surface, catalog, plate, *built, baseline);
                    timings.add("fit " + plate.id, fit.elapsedMs());
                    const Stopwatch exporting;
                    if (writeStl(exportFile.path(), built->shell)) {
                        timings.add("export " + plate.id + " (binary STL)", exporting.elapsedMs());
                    }
                }
            }
        }
    }
    facts.regionTriangles = median(regionTriangles);
    return facts;
}

} // namespace

int runBench(std::span<const std::string> words, CliStreams& io)
{
    const auto arguments = Arguments::parse(
        words, withSurfaceOptions({{"subdivide", true}, {"keep-subdivided", true}, {"runs", true}}));
    if (!arguments) {
        return usageError(io, kName, arguments.error());
    }
    const auto source = surfaceSourceFrom(*arguments);
    const auto subdivisions = arguments->integer("subdivide", 0, limits::kSubdivisions);
    const auto runs = arguments->integer("runs", 10, limits::kRuns);
    if (!source || !subdivisions || !runs) {
        return usageError(io, kName,
                          !source         ? source.error()
                          : !subdivisions ? subdivisions.error()
                                          : runs.error());
    }
    if (arguments->value("keep-subdivided") && *subdivisions == 0) {
        return usageError(io, kName, "--keep-subdivided needs --subdivide N");
    }
    const auto catalog = Catalog::builtin();
    if (!catalog) {
        return commandError(io, kName, ExitBadInput, catalog.error());
    }
    Timings timings;
    const TemporaryFile subdividedFile("subdivided.stl");
    const std::string* keep = arguments->value("keep-subdivided");
    auto loadSource = *subdivisions > 0
                          ? subdividedSource(*source, *subdivisions,
                                             keep ? *keep : subdividedFile.path().string(), timings, io)
                          : Expected<SurfaceSource>(*source);
    if (!loadSource) {
        return commandError(io, kName, ExitBadInput, loadSource.error());
    }
    const auto surface = benchLoading(*loadSource, *runs, timings, io);
    if (!surface) {
        return commandError(io, kName, ExitBadInput, surface.error());
    }
    const auto placements = benchPlacements(**surface, *catalog, kMaxPoints);
    if (placements.empty()) {
        return commandError(io, kName, ExitPlacementFailed,
                            "no point of '" + source->path.string() + "' has room for " +
                                longestPlate(*catalog).id);
    }
    benchQueries(**surface, "", *runs, timings);
    const PlateBenchFacts facts = benchPlates(**surface, *catalog, placements, *runs, timings);
    // A whole export of 1000 plates takes a second: a few runs are enough.
    if (Status exported = benchExport(*loadSource, **surface, *catalog, longestPlate(*catalog), placements,
                                      std::min(*runs, 3), timings);
        !exported) {
        return commandError(io, kName, ExitBadInput, exported.error());
    }
    // A bone the mirror does not register onto (not near symmetric) leaves its rows out, not the others.
    if (Status fragments = benchFragments(**surface, placements, *runs, timings); !fragments) {
        io.err << "platefit bench: no fragment rows: " << fragments.error() << '\n';
    }
    // A template the bone's shape refuses at these points leaves its row out, not the others.
    if (Status made = benchTemplate(*loadSource, longestPlate(*catalog), placements, *runs, timings); !made) {
        io.err << "platefit bench: no template row: " << made.error() << '\n';
    }

    const PlateSpec& longest = longestPlate(*catalog);
    io.out << "surface " << source->path.string() << ": " << (*surface)->mesh().triangles.size()
           << " triangles";
    if (*subdivisions > 0) {
        io.out << " (subdivided " << *subdivisions << " times)";
    }
    io.out << ", " << placements.size() << " points, " << *runs << " runs\n";
    timings.print(io.out);
    const double brute = timings.median("brute-force cascade " + longest.id);
    char line[160];
    std::snprintf(line, sizeof line, "brute force / BVH cascade: %.0fx   brute force / walk: %.0fx\n",
                  brute / std::max(timings.median("baseline cascade " + longest.id), 1e-9),
                  brute / std::max(timings.median("baseline walk " + longest.id), 1e-9));
    io.out << line;
    const auto ratio = [&timings](const char* over, const char* under) {
        return timings.median(over) / std::max(timings.median(under), 1e-9);
    };
    if (timings.has(catRow)) {
        std::snprintf(line, sizeof line, "load / cat of the file: %.1fx\n", ratio(loadRow, catRow));
        io.out << line;
    }
    std::snprintf(line, sizeof line, "export of %d plates / of 1: %.2fx   / their shells alone: %.2fx\n",
                  manyPlates, ratio(exportManyRow, exportOneRow), ratio(exportManyRow, shellsManyRow));
    io.out << line;
    io.out << "brute force tests each ray against the " << static_cast<long>(facts.regionTriangles)
           << " triangles (median) with a corner within " << 2.0f * baselineHalfLength(longest)
           << " mm of the centre\n"
           << "the cascade covered the plate at " << facts.cascadeComplete << " of " << placements.size()
           << " points (the walk at all of them)\n";
    return ExitOk;
}

} // namespace platefit
