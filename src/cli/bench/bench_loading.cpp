// Loading rows of the benchmark (see bench_loading.h).
#include "cli/bench/detail/bench_loading.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <cstdint>

#include "cli/detail/input_surface.h"
#include "core/file_formats.h"
#include "core/file_io.h"
#include "core/stopwatch.h"
#include "mesh/mesh_io.h"
#include "mesh/subdivide.h"

namespace platefit {

namespace {

// Raw triangles as the file has them, to time welding on its own (surface files only).
Expected<TriMesh> readRaw(const SurfaceSource& source)
{
    const FileFormat* format = formatOfName(source.path);
    return format != nullptr && format->id == FileFormatId::Obj ? readObj(source.path) : readStl(source.path);
}

// What `cat FILE > /dev/null` costs: every byte read, in 1 MB blocks (through
// the guarded reader, as the loaders read).
double catMs(const std::filesystem::path& path)
{
    const Stopwatch clock;
    Expected<InputFile> in = InputFile::open(path);
    if (in.ok()) {
        std::vector<char> block(std::size_t{1} << 20);
        for (std::uint64_t left = in->size(); left > 0;) {
            const std::size_t bytes = std::size_t(std::min<std::uint64_t>(left, block.size()));
            if (!in->read(block.data(), bytes)) {
                break;
            }
            left -= bytes;
        }
    }
    return clock.elapsedMs();
}

} // namespace

Expected<SurfaceSource> subdividedSource(const SurfaceSource& source, int subdivisions,
                                         const std::filesystem::path& file, Timings& timings, CliStreams& io)
{
    auto mesh = loadBoneMesh(source);
    if (!mesh) {
        return Error{mesh.error()};
    }
    printLoadWarnings(mesh->report, io.err);
    const Stopwatch subdivide;
    const TriMesh fine = subdivideMidpoint(mesh->mesh, subdivisions);
    timings.add("subdivide x" + std::to_string(subdivisions) + " (once)", subdivide.elapsedMs());
    if (Status written = writeStl(file, fine); !written) {
        return Error{written.error()};
    }
    SurfaceSource subdivided;
    subdivided.path = file;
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
        timings.add(loadRow, loadMs);
        if (!source.iso) {
            timings.add(catRow, catMs(source.path));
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

} // namespace platefit
