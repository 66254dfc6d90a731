// Synthetic CT and the timing of read + isosurface (see volume_bench.h).
#include "cli/bench/detail/volume_bench.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <iomanip>
#include <thread>
#include <vector>

#include "cli/arguments.h"
#include "cli/bench/detail/bench_support.h"
#include "cli/cli.h"
#include "cli/commands.h"
#include "core/stopwatch.h"
#include "volume/isosurface.h"
#include "volume/volume.h"

namespace platefit {

namespace {

constexpr float boneIso = 300.0f;

// Hounsfield units of a head: air outside, soft tissue inside, a skull shell of
// 7 mm whose middle layer is porous (a gyroid), so the surface has the many small
// holes of real cancellous bone.
std::int16_t headHu(glm::vec3 p, glm::vec3 radii)
{
    const float r = glm::length(p / radii);
    if (r > 1.04f) {
        return -1000;
    }
    if (r > 1.0f) {
        return 40; // skin
    }
    const float depth = (1.0f - r) * radii.x; // mm below the outer skull surface (roughly)
    if (depth > 7.0f) {
        return 40;
    }
    if (depth < 2.0f || depth > 5.0f) {
        return 1200; // cortical tables
    }
    const float f = 0.9f;
    const float gyroid = std::sin(f * p.x) * std::cos(f * p.y) + std::sin(f * p.y) * std::cos(f * p.z) +
                         std::sin(f * p.z) * std::cos(f * p.x);
    return std::int16_t(300.0f + 600.0f * gyroid);
}

std::vector<std::int16_t> syntheticHead(glm::ivec3 dims, glm::vec3 spacing)
{
    std::vector<std::int16_t> voxels(std::size_t(dims.x) * dims.y * dims.z);
    const glm::vec3 extent = glm::vec3(dims - 1) * spacing;
    const glm::vec3 radii = 0.45f * extent;
    const auto fill = [&](int zBegin, int zEnd) {
        for (int k = zBegin; k < zEnd; ++k) {
            for (int j = 0; j < dims.y; ++j) {
                std::int16_t* row = voxels.data() + (std::size_t(k) * dims.y + j) * dims.x;
                for (int i = 0; i < dims.x; ++i) {
                    row[i] = headHu(glm::vec3(i, j, k) * spacing - 0.5f * extent, radii);
                }
            }
        }
    };
    std::thread half([&] { fill(0, dims.z / 2); });
    fill(dims.z / 2, dims.z);
    half.join();
    return voxels;
}

Status writeNrrd16(const std::filesystem::path& path, glm::ivec3 dims, glm::vec3 spacing,
                   const std::vector<std::int16_t>& voxels)
{
    std::ofstream out(path, std::ios::binary);
    out << "NRRD0004\ntype: short\ndimension: 3\nspace: left-posterior-superior\nsizes: " << dims.x << " "
        << dims.y << " " << dims.z << "\nspace directions: (" << spacing.x << ",0,0) (0," << spacing.y
        << ",0) (0,0," << spacing.z << ")\nendian: little\nencoding: raw\nspace origin: (0,0,0)\n\n";
    out.write(reinterpret_cast<const char*>(voxels.data()),
              std::streamsize(voxels.size() * sizeof(std::int16_t)));
    if (!out) {
        return fail("cannot write the benchmark volume '" + path.string() + "'");
    }
    return Done{};
}

} // namespace

Status runVolumeBenchmark(const VolumeBenchOptions& options, std::ostream& out)
{
    const glm::vec3 spacing(0.5f, 0.5f, 0.8f);
    const std::filesystem::path folder =
        options.scratch.empty() ? std::filesystem::temp_directory_path() : options.scratch;
    const std::filesystem::path path =
        options.keep.empty() ? folder / "platefit_bench_volume.nrrd" : options.keep;
    out << "synthetic head CT " << options.dims.x << " x " << options.dims.y << " x " << options.dims.z
        << " int16, written to " << path.string() << '\n';
    if (Status written = writeNrrd16(path, options.dims, spacing, syntheticHead(options.dims, spacing));
        !written) {
        return written;
    }
    // The isosurface on one thread and on every hardware thread (or as --threads says).
    const int hardware = int(std::max(1u, std::thread::hardware_concurrency()));
    std::vector<int> threadCounts{options.threads > 0 ? options.threads : hardware};
    if (options.threads == 0 && hardware > 1) {
        threadCounts.insert(threadCounts.begin(), 1);
    }
    std::vector<double> readMs;
    std::vector<std::vector<double>> surfaceMs(threadCounts.size());
    std::size_t triangles = 0, kept = 0, pieces = 0;
    for (int run = 0; run < std::max(options.runs, 1); ++run) {
        const Stopwatch clock;
        Expected<Volume> volume = readVolume(path);
        if (!volume) {
            std::filesystem::remove(path);
            return fail(volume.error());
        }
        readMs.push_back(clock.elapsedMs());
        for (std::size_t t = 0; t < threadCounts.size(); ++t) {
            const Stopwatch extraction;
            const Isosurface surface =
                extractIsosurface(*volume, {boneIso, options.step, true, threadCounts[t]});
            surfaceMs[t].push_back(extraction.elapsedMs());
            triangles = surface.trianglesExtracted;
            kept = surface.mesh.triangles.size();
            pieces = surface.pieces;
        }
    }
    if (options.keep.empty()) {
        std::filesystem::remove(path);
    }
    const double voxels = double(options.dims.x) * options.dims.y * options.dims.z;
    const double surface = median(surfaceMs.back()), total = median(readMs) + surface;
    out << std::fixed << std::setprecision(1) << "  read NRRD            " << std::setw(8) << median(readMs)
        << " ms\n";
    for (std::size_t t = 0; t < threadCounts.size(); ++t) {
        out << "  isosurface, " << threadCounts[t] << (threadCounts[t] == 1 ? " thread " : " threads")
            << std::setw(8) << median(surfaceMs[t]) << " ms   (" << triangles << " triangles in " << pieces
            << " pieces; the largest, kept, has " << kept << "; step " << options.step << ")\n";
    }
    out << "  read + isosurface    " << std::setw(8) << total << " ms   (medians of " << readMs.size()
        << ")\n"
        << std::setprecision(0) << "  voxels/s             " << std::setw(8)
        << voxels / (surface / 1000.0) / 1e6 << " M (isosurface), " << voxels / (total / 1000.0) / 1e6
        << " M (with reading)\n"
        << "  triangles/s          " << std::setw(8) << double(triangles) / (surface / 1000.0) / 1e6
        << " M (published flying edges: about 60 M triangles/s serial)\n";
    if (threadCounts.size() == 2) {
        out << std::setprecision(2) << "  isosurface " << threadCounts[1]
            << " threads / 1 thread: " << median(surfaceMs[1]) / std::max(median(surfaceMs[0]), 1e-9)
            << "x\n";
    }
    return Done{};
}

std::string_view benchVolumeUsage()
{
    return R"(usage: platefit bench-volume [--size X,Y,Z] [--runs K] [--step K] [--threads N] [--scratch DIR]
                            [--keep-volume OUT.nrrd]

Writes a synthetic 16-bit head CT (default 512 x 512 x 300 voxels of
0.5 x 0.5 x 0.8 mm: skull with porous bone) to a temporary NRRD, then times
reading it and extracting the bone surface at 300 HU, as medians of K runs
(default 3), on one thread and on every hardware thread, with their ratio.
Prints voxels/s and triangles/s.

  --size X,Y,Z   voxels along each axis
  --step K       voxel step of the isosurface (default 1)
  --threads N    isosurface threads (default: 1, then one per hardware thread)
  --scratch DIR  where the temporary NRRD goes (default: the system's temp folder)
  --keep-volume OUT.nrrd  write the NRRD there and keep it (for bench/convert_vs_vtk.sh)

exit codes: 0 ok, 2 usage, 3 the temporary file cannot be written or read
)";
}

int runBenchVolume(std::span<const std::string> words, CliStreams& io)
{
    constexpr std::string_view name = "bench-volume";
    const std::vector<OptionSpec> specs{{"size", true},    {"runs", true},    {"step", true},
                                        {"threads", true}, {"scratch", true}, {"keep-volume", true}};
    const auto arguments = Arguments::parse(words, specs);
    if (!arguments) {
        return usageError(io, name, arguments.error());
    }
    VolumeBenchOptions options;
    if (arguments->value("size")) {
        const auto size = arguments->vec3("size", limits::kBenchVolumeAxis);
        if (!size) {
            return usageError(io, name, size.error());
        }
        options.dims = glm::ivec3(*size);
    }
    const auto runs = arguments->integer("runs", options.runs, limits::kRuns);
    const auto step = arguments->integer("step", options.step, limits::kVoxelStep);
    const auto threads = arguments->integer("threads", options.threads, limits::kThreads);
    for (const auto* value : {&runs, &step, &threads}) {
        if (!*value) {
            return usageError(io, name, value->error());
        }
    }
    options.runs = *runs;
    options.step = *step;
    options.threads = *threads;
    if (const std::string* scratch = arguments->value("scratch")) {
        options.scratch = *scratch;
    }
    if (const std::string* keep = arguments->value("keep-volume")) {
        options.keep = *keep;
    }
    const Status done = runVolumeBenchmark(options, io.out);
    return done ? ExitOk : commandError(io, name, ExitBadInput, done.error());
}

} // namespace platefit
