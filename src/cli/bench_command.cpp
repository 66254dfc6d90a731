// `platefit bench`: medians of every step of the planning job on one surface,
// and the original tool's brute-force cascade on the same points to compare.
#include <algorithm>
#include <cctype>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <map>

#include "cli/arguments.h"
#include "cli/bench_points.h"
#include "cli/brute_force_baseline.h"
#include "cli/cli.h"
#include "cli/commands.h"
#include "cli/input_surface.h"
#include "geometry/stopwatch.h"
#include "geometry/subdivide.h"
#include "planning/plate_pipeline.h"

namespace platefit {

std::string_view benchUsage()
{
    return R"(usage: platefit bench --mesh FILE [--scale S] [--subdivide N] [--runs K]

Times each step of the planning job on the bone surface in FILE and prints the
median of each, in ms:
  load (read, clean, weld, normals), weld alone, subdivide, BVH build,
  baseline walk and cascade (longest plate), the original tool's brute-force
  cascade (every ray against every triangle near the centre, Möller–Trumbore,
  no BVH), implant build for each plate, export of the longest plate to a
  temporary binary STL; and the brute-force / BVH ratios.
Baselines and implants are measured at up to 8 fixed points of the surface
(rays from outside toward the centre of the bounding box along the 26 cube
directions; a point is used when the longest plate fits there).

  --mesh FILE     the bone surface (.stl or .obj, mm)
  --scale S       multiply the surface's coordinates by S
  --subdivide N   split every triangle into 4, N times (4^N as many triangles:
                  N = 2 makes the 100k-triangle skull 1.6 M), write the result to a
                  temporary STL and time loading and the BVH on that
  --runs K        repetitions of each measurement, default 10

exit codes: 0 ok, 2 usage, 3 unreadable input, 4 no point of the surface fits a plate
)";
}

namespace {

constexpr std::string_view kName = "bench";
constexpr std::size_t kMaxPoints = 8;

double median(std::vector<double> values)
{
    if (values.empty()) {
        return 0.0;
    }
    const auto middle = values.begin() + static_cast<std::ptrdiff_t>(values.size() / 2);
    std::nth_element(values.begin(), middle, values.end());
    return *middle;
}

// Named series of timings, printed in the order they were first recorded.
class Timings {
public:
    void add(const std::string& row, double ms)
    {
        if (!m_series.count(row)) {
            m_order.push_back(row);
        }
        m_series[row].push_back(ms);
    }
    double median(const std::string& row) const
    {
        const auto it = m_series.find(row);
        return it == m_series.end() ? 0.0 : platefit::median(it->second);
    }
    void print(std::ostream& out) const
    {
        char line[128];
        std::snprintf(line, sizeof line, "%-34s %12s %8s\n", "step", "median ms", "samples");
        out << line;
        for (const std::string& row : m_order) {
            std::snprintf(line, sizeof line, "%-34s %12.4f %8zu\n", row.c_str(), median(row),
                          m_series.at(row).size());
            out << line;
        }
    }

private:
    std::vector<std::string> m_order;
    std::map<std::string, std::vector<double>> m_series;
};

// Raw triangles as the file has them, to time welding on its own (surface files only).
Expected<TriMesh> readRaw(const SurfaceSource& source)
{
    std::string extension = source.path.extension().string();
    std::transform(extension.begin(), extension.end(), extension.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return extension == ".obj" ? readObj(source.path) : readStl(source.path);
}

// A file in the temporary folder, removed when this goes out of scope.
class TemporaryFile {
public:
    explicit TemporaryFile(const std::string& name)
        : m_path(std::filesystem::temp_directory_path() /
                 ("platefit_bench_" +
                  std::to_string(std::chrono::steady_clock::now().time_since_epoch().count()) + "_" + name))
    {
    }
    ~TemporaryFile()
    {
        std::error_code ignored;
        std::filesystem::remove(m_path, ignored);
    }
    TemporaryFile(const TemporaryFile&) = delete;
    TemporaryFile& operator=(const TemporaryFile&) = delete;
    const std::filesystem::path& path() const { return m_path; }

private:
    std::filesystem::path m_path;
};

// The subdivided surface is written to a file so that loading is measured on a
// file of that size, as a user's would be.
Expected<SurfaceSource> subdividedSource(const SurfaceSource& source, int subdivisions,
                                         const TemporaryFile& file, Timings& timings, CliStreams& io)
{
    auto mesh = loadBoneMesh(source);
    if (!mesh) {
        return Error{mesh.error()};
    }
    printLoadWarnings(mesh->report, io.err);
    const Stopwatch subdivide;
    const TriMesh fine = subdivideMidpoint(mesh->mesh, subdivisions);
    timings.add("subdivide x" + std::to_string(subdivisions) + " (once)", subdivide.elapsedMs());
    if (Status written = writeStl(file.path(), fine); !written) {
        return Error{written.error()};
    }
    SurfaceSource subdivided;
    subdivided.path = file.path();
    return subdivided;
}

Expected<std::shared_ptr<const Surface>> benchLoading(const SurfaceSource& source, int runs, Timings& timings,
                                                      CliStreams& io)
{
    std::shared_ptr<const Surface> surface;
    for (int run = 0; run < runs; ++run) {
        const Stopwatch load;
        auto mesh = loadBoneMesh(source);
        if (!mesh) {
            return Error{mesh.error()};
        }
        const double loadMs = load.elapsedMs();
        if (run == 0) {
            printLoadWarnings(mesh->report, io.err); // once
        }
        timings.add("load (read+clean+weld+normals)", loadMs);
        if (!source.iso) {
            if (auto raw = readRaw(source)) {
                const Stopwatch weld;
                weldIdenticalPositions(*raw);
                timings.add("  weld alone", weld.elapsedMs());
            }
        }
        const Stopwatch bvh;
        auto built = Surface::build(std::make_shared<const TriMesh>(std::move(mesh->mesh)));
        if (!built) {
            return Error{built.error()};
        }
        timings.add("BVH build", bvh.elapsedMs());
        timings.add("load + BVH", loadMs + bvh.elapsedMs());
        surface = std::move(*built);
    }
    return surface;
}

struct PlateBenchFacts {
    double regionTriangles = 0.0;    // median, in the brute force's region of interest
    std::size_t cascadeComplete = 0; // points where the cascade covered the plate
};

PlateBenchFacts benchPlates(const Surface& surface, const Catalog& catalog,
                            const std::vector<Placement>& placements, int runs, Timings& timings)
{
    PlateBenchFacts facts;
    std::vector<double> regionTriangles;
    const PlateSpec& longest = longestPlate(catalog);
    const TemporaryFile exportFile("plate.stl");
    const std::string walkRow = "baseline walk " + longest.article;
    const std::string cascadeRow = "baseline cascade " + longest.article;
    const std::string bruteRow = "brute-force cascade " + longest.article;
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
            BaselineRequest plateRequest;
            plateRequest.placement = placement;
            plateRequest.halfLength = baselineHalfLength(plate);
            const Baseline baseline = computeBaseline(surface, plateRequest);
            for (int run = 0; run < runs && baseline.complete(); ++run) {
                const Stopwatch implant;
                const auto built = buildImplant(plate, catalog.rings(), baseline);
                timings.add("implant " + plate.article, implant.elapsedMs());
                if (built && &plate == &longest) {
                    const Stopwatch exporting;
                    if (writeStl(exportFile.path(), built->shell)) {
                        timings.add("export " + plate.article + " (binary STL)", exporting.elapsedMs());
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
    const auto arguments = Arguments::parse(words, withSurfaceOptions({{"subdivide", true}, {"runs", true}}));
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
    const auto catalog = Catalog::builtin();
    if (!catalog) {
        return commandError(io, kName, ExitBadInput, catalog.error());
    }
    Timings timings;
    const TemporaryFile subdividedFile("subdivided.stl");
    auto loadSource = *subdivisions > 0
                          ? subdividedSource(*source, *subdivisions, subdividedFile, timings, io)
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
                                longestPlate(*catalog).article);
    }
    const PlateBenchFacts facts = benchPlates(**surface, *catalog, placements, *runs, timings);

    const PlateSpec& longest = longestPlate(*catalog);
    io.out << "surface " << source->path.string() << ": " << (*surface)->mesh().triangles.size()
           << " triangles";
    if (*subdivisions > 0) {
        io.out << " (subdivided " << *subdivisions << " times)";
    }
    io.out << ", " << placements.size() << " points, " << *runs << " runs\n";
    timings.print(io.out);
    const double brute = timings.median("brute-force cascade " + longest.article);
    char line[160];
    std::snprintf(line, sizeof line, "brute force / BVH cascade: %.0fx   brute force / walk: %.0fx\n",
                  brute / std::max(timings.median("baseline cascade " + longest.article), 1e-9),
                  brute / std::max(timings.median("baseline walk " + longest.article), 1e-9));
    io.out << line;
    io.out << "brute force tests each ray against the " << static_cast<long>(facts.regionTriangles)
           << " triangles (median) with a corner within " << 2.0f * baselineHalfLength(longest)
           << " mm of the centre\n"
           << "the cascade covered the plate at " << facts.cascadeComplete << " of " << placements.size()
           << " points (the walk at all of them)\n";
    return ExitOk;
}

} // namespace platefit
