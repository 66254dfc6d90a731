// Reading STL files, binary or ASCII. The format is decided by content: many
// binary files start their 80-byte header with "solid", so the word alone
// proves nothing; a size of exactly 84 + 50 * count bytes does.
#include <algorithm>
#include <bit>
#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include "core/file_io.h"
#include "core/parallel_shares.h"
#include "mesh/detail/stl_reading.h"
#include "mesh/mesh_io.h"

namespace platefit {

using stl_reading::StlCorners;
using stl_reading::TriangleCollector;

static_assert(std::endian::native == std::endian::little,
              "binary STL is little-endian and is read by memcpy");

namespace {

constexpr std::size_t kHeaderBytes = 80;
constexpr std::size_t kPreambleBytes = kHeaderBytes + 4;
constexpr std::size_t kTriangleBytes = 50;

glm::vec3 readVec3(const char* bytes)
{
    glm::vec3 v;
    std::memcpy(&v, bytes, sizeof v);
    return v;
}

void addBinaryTriangles(TriangleCollector& triangles, const char* triangle, std::size_t count)
{
    for (std::size_t t = 0; t < count; ++t, triangle += kTriangleBytes) {
        // Skip the stored facet normal: it is often wrong or zero, and recomputed anyway.
        triangles.add(readVec3(triangle + 12), readVec3(triangle + 24), readVec3(triangle + 36));
    }
}

// The triangles of a binary STL, read block by block from just after the
// preamble so the file is never held whole (80 MB at 1.6 M triangles, all of
// it fresh memory to fault in). Bytes after the last triangle are padding
// some exporters add, and are not read. Welded, a large file is read in a
// share of its triangles per hardware thread, each share welded on its own
// and then joined to those before it (Welder::finishInOrder): the same mesh as one
// weld of the whole, in about half the time on two cores.
Expected<WeldedMesh> readBinaryTriangles(const InputFile& file, const std::filesystem::path& path,
                                         std::uint32_t count, std::size_t* nonFiniteDropped,
                                         StlCorners corners, Progress* progress)
{
    constexpr std::size_t kMinTrianglesPerShare = 50000;
    const std::size_t shares = corners == StlCorners::Welded ? sharesFor(count, kMinTrianglesPerShare) : 1;
    const auto start = [&](std::size_t share) { return std::uint64_t{shareStart(count, share, shares)}; };
    std::vector<TriangleCollector> collected;
    collected.reserve(shares);
    for (std::size_t share = 0; share < shares; ++share) {
        // The first share ends up holding them all.
        collected.emplace_back(start(share + 1) - start(share), corners, share == 0 ? count - start(1) : 0);
    }
    std::vector<char> failed(shares, 0);
    runShares(shares, [&](std::size_t share) {
        constexpr std::uint64_t kBlockTriangles = 8192;
        std::vector<char> block(kBlockTriangles * kTriangleBytes);
        for (std::uint64_t t = start(share); t < start(share + 1);) {
            const std::uint64_t triangles = std::min(start(share + 1) - t, kBlockTriangles);
            if (!file.readAt(block.data(), triangles * kTriangleBytes, kPreambleBytes + t * kTriangleBytes)) {
                failed[share] = 1;
                return;
            }
            addBinaryTriangles(collected[share], block.data(), triangles);
            t += triangles;
            if (share == 0) { // one thread reports; the shares are alike and run side by side
                reportProgress(progress, "loading",
                               kStlReadShare * double(t - start(0)) /
                                   double(std::max<std::uint64_t>(start(1), 1)));
            }
        }
    });
    if (std::find(failed.begin(), failed.end(), 1) != failed.end()) {
        return fail(cannotRead(path) + "the file shrank or failed while it was read");
    }
    return shares == 1 ? collected.front().finish(nonFiniteDropped)
                       : TriangleCollector::finishInOrder(collected, nonFiniteDropped);
}

// The format is decided from the first bytes and the size alone: a binary
// STL's preamble says how long it is, so a file of any size (a sparse 2 GB one
// whose count is 0) is judged without reading it all. Only ASCII is read whole.
Expected<WeldedMesh> readStlAs(const std::filesystem::path& path, std::size_t* nonFiniteDropped,
                               StlCorners corners, Progress* progress = nullptr)
{
    Expected<InputFile> file = InputFile::open(path);
    if (!file) {
        return Error{file.error()};
    }
    const std::string prefix = cannotRead(path);
    const std::uint64_t size = file->size();
    if (size == 0) {
        return fail(prefix + "the file is empty");
    }
    // As much as looksLikeText looks at.
    std::string head(std::size_t(std::min<std::uint64_t>(size, 1024)), '\0');
    if (!file->read(head.data(), head.size())) {
        return fail(prefix + "the file shrank or failed while it was read");
    }
    std::uint32_t count = 0;
    std::uint64_t expectedSize = 0;
    if (size >= kPreambleBytes) {
        std::memcpy(&count, head.data() + kHeaderBytes, sizeof count);
        expectedSize = kPreambleBytes + std::uint64_t{kTriangleBytes} * count;
        if (size == expectedSize) {
            return readBinaryTriangles(*file, path, count, nonFiniteDropped, corners, progress);
        }
    }
    if (stl_reading::looksLikeText(head)) {
        auto text = readWholeFile(path);
        if (!text) {
            return Error{text.error()};
        }
        if (stl_reading::startsWithSolid(*text)) {
            return stl_reading::parseAsciiStl(*text, path, corners, nonFiniteDropped);
        }
        return fail(prefix + "not an STL file: text that does not start with 'solid'");
    }
    if (size < kPreambleBytes) {
        return fail(prefix + "the file is too short for a binary STL (" + std::to_string(size) +
                    " bytes; the header alone has 84)");
    }
    if (size < expectedSize) {
        const std::uint64_t complete = (size - kPreambleBytes) / kTriangleBytes;
        return fail(prefix + "file ends after " + std::to_string(complete) + " of " + std::to_string(count) +
                    " triangles (binary STL of " + std::to_string(size) + " bytes, " +
                    std::to_string(expectedSize) + " expected)");
    }
    return readBinaryTriangles(*file, path, count, nonFiniteDropped, corners, progress);
}

} // namespace

Expected<TriMesh> readStl(const std::filesystem::path& path, std::size_t* nonFiniteDropped)
{
    Expected<WeldedMesh> read = readStlAs(path, nonFiniteDropped, StlCorners::AsInFile);
    if (!read) {
        return Error{read.error()};
    }
    return std::move(read->mesh);
}

Expected<WeldedMesh> readStlWelded(const std::filesystem::path& path, std::size_t* nonFiniteDropped,
                                   Progress* progress)
{
    return readStlAs(path, nonFiniteDropped, StlCorners::Welded, progress);
}

} // namespace platefit
