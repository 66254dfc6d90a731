// Marching cubes over the volume, layer by layer of cells, in slabs that run on
// separate threads, each into its own buffers (joined in isosurface_join.cpp). Edge vertices are cached per
// slice so each is made once; a cache entry is trusted only when its vertex id was
// made since the slice came into use, which spares clearing the caches.
#include "volume/isosurface.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <numeric>
#include <thread>

#include "volume/detail/isosurface_cases.h"
#include "volume/detail/isosurface_slabs.h"
#include "volume/detail/volume_io.h"

namespace platefit {

namespace {

// The volume as the extraction sees it: every step-th voxel, index units of one step.
struct Grid {
    const float* values = nullptr;
    glm::ivec3 n{0};
    std::size_t stride[3] = {0, 0, 0};
    float iso = 0.0f;
    glm::mat3 linear{1.0f};          // grid index -> world
    glm::mat3 gradientToWorld{1.0f}; // inverse transpose of linear
    glm::vec3 origin{0.0f};

    float value(glm::ivec3 p) const
    {
        return values[std::size_t(p.x) * stride[0] + std::size_t(p.y) * stride[1] +
                      std::size_t(p.z) * stride[2]];
    }
    bool contains(glm::ivec3 p) const
    {
        return p.x >= 0 && p.y >= 0 && p.z >= 0 && p.x < n.x && p.y < n.y && p.z < n.z;
    }
    // Central differences, one-sided at the border, in grid units.
    glm::vec3 gradient(glm::ivec3 p) const
    {
        const float* at = values + std::size_t(p.x) * stride[0] + std::size_t(p.y) * stride[1] +
                          std::size_t(p.z) * stride[2];
        glm::vec3 g;
        for (int a = 0; a < 3; ++a) {
            const bool hasLow = p[a] > 0, hasHigh = p[a] < n[a] - 1;
            const float low = hasLow ? *(at - stride[a]) : *at;
            const float high = hasHigh ? *(at + stride[a]) : *at;
            g[a] = hasLow && hasHigh ? 0.5f * (high - low) : high - low;
        }
        return g;
    }
};

// The layers of cells done over every slab, told to the progress by one slab
// (the isosurface's last few per cent, joining the slabs, are not counted).
struct LayerCount {
    std::atomic<int>& done;
    int total = 1;
    Progress* progress = nullptr;
    bool reports = false;

    // False once the work is to stop.
    bool layerDone()
    {
        const int now = done.fetch_add(1, std::memory_order_relaxed) + 1;
        if (reports) {
            reportProgress(progress, "isosurface", 0.95 * double(now) / double(total));
        }
        return !progressCancelled(progress);
    }
};

class SlabExtractor {
public:
    SlabExtractor(const Grid& grid, const CaseTable& table, bool flip)
        : m_grid(grid), m_table(table), m_flip(flip), m_px(grid.n.x + 2),
          m_sliceSize(std::size_t(grid.n.x + 2) * std::size_t(grid.n.y + 2))
    {
    }

    // Cells between slices k and k + 1 for k in [begin, end); k runs from -1 to n.z - 1.
    // Every layer done is counted; stops early (the slab left unfinished) once
    // the progress is cancelled.
    Slab run(int begin, int end, LayerCount& count)
    {
        Slab slab;
        reserveOutput(begin, end);
        SliceCache bottom{std::vector<std::uint32_t>(m_sliceSize, noVertex),
                          std::vector<std::uint32_t>(m_sliceSize, noVertex), 0};
        SliceCache top = bottom;
        m_z.assign(m_sliceSize, noVertex);
        std::vector<std::uint8_t> lowMask(m_sliceSize), highMask(m_sliceSize);
        buildMask(begin, lowMask);
        for (int k = begin; k < end; ++k) {
            buildMask(k + 1, highMask);
            m_zValidFrom = std::uint32_t(m_mesh.positions.size());
            processLayer(k, lowMask, highMask, bottom, top);
            if (k == begin) {
                slab.first = bottom;
            }
            std::swap(lowMask, highMask);
            std::swap(bottom, top);
            top.validFrom = std::uint32_t(m_mesh.positions.size());
            if (!count.layerDone()) {
                break;
            }
        }
        slab.last = bottom;
        slab.last.keepOnlyValid();
        slab.mesh = std::move(m_mesh);
        return slab;
    }

private:
    static std::uint64_t word(const std::vector<std::uint8_t>& mask, std::size_t at)
    {
        std::uint64_t w;
        std::memcpy(&w, mask.data() + at, sizeof(w));
        return w;
    }

    int cellCode(const std::uint8_t* m0, const std::uint8_t* m1, std::size_t idx) const
    {
        const std::size_t px = m_px;
        return m0[idx] | m0[idx + 1] << 1 | m0[idx + px] << 2 | m0[idx + px + 1] << 3 | m1[idx] << 4 |
               m1[idx + 1] << 5 | m1[idx + px] << 6 | m1[idx + px + 1] << 7;
    }

    // Growing the output vectors would copy and page-fault hundreds of MB: their
    // sizes are estimated from every 8th layer and reserved (in huge pages) up front.
    void reserveOutput(int begin, int end)
    {
        constexpr int every = 8;
        std::vector<std::uint8_t> low(m_sliceSize), high(m_sliceSize);
        std::size_t triangles = 0;
        int sampled = 0;
        for (int k = begin; k < end; k += every, ++sampled) {
            buildMask(k, low);
            buildMask(k + 1, high);
            for (std::size_t idx = 0; idx + m_px + 1 < m_sliceSize; ++idx) {
                triangles += m_table[cellCode(low.data(), high.data(), idx)].triangles.size();
            }
        }
        const std::size_t estimate = triangles * std::size_t(end - begin) / std::size_t(std::max(sampled, 1));
        const std::size_t reserveTriangles = estimate + estimate / 4 + 1024;
        const std::size_t reserveVertices = reserveTriangles * 6 / 10 + 1024;
        reserveMesh(m_mesh, reserveTriangles, reserveVertices);
    }

    void buildMask(int k, std::vector<std::uint8_t>& mask) const
    {
        std::fill(mask.begin(), mask.end(), std::uint8_t(0));
        if (k < 0 || k >= m_grid.n.z) {
            return;
        }
        for (int j = 0; j < m_grid.n.y; ++j) {
            const float* row =
                m_grid.values + std::size_t(j) * m_grid.stride[1] + std::size_t(k) * m_grid.stride[2];
            std::uint8_t* out = mask.data() + std::size_t(j + 1) * m_px + 1;
            const std::size_t sx = m_grid.stride[0];
            const float iso = m_grid.iso;
            for (int i = 0; i < m_grid.n.x; ++i) {
                out[i] = row[std::size_t(i) * sx] >= iso ? 1 : 0;
            }
        }
    }

    void processLayer(int k, const std::vector<std::uint8_t>& m0, const std::vector<std::uint8_t>& m1,
                      SliceCache& bottom, SliceCache& top)
    {
        const std::size_t px = m_px;
        for (int j = -1; j < m_grid.n.y; ++j) {
            const std::size_t rowStart = std::size_t(j + 1) * px;
            const std::size_t rowEnd = rowStart + std::size_t(m_grid.n.x + 1);
            for (std::size_t idx = rowStart; idx < rowEnd; ++idx) {
                // Most cells are all air or all bone: skip 7 at a time when the 8 corner
                // bytes of both rows of both slices agree.
                if (idx + 8 <= rowEnd) {
                    const std::uint64_t any =
                        word(m0, idx) | word(m0, idx + px) | word(m1, idx) | word(m1, idx + px);
                    const std::uint64_t all =
                        word(m0, idx) & word(m0, idx + px) & word(m1, idx) & word(m1, idx + px);
                    if (any == 0 || all == 0x0101010101010101ull) {
                        idx += 6;
                        continue;
                    }
                }
                const int i = int(idx - rowStart) - 1;
                const int code = cellCode(m0.data(), m1.data(), idx);
                if (code == 0 || code == 255) {
                    continue;
                }
                emitCell(code, glm::ivec3(i, j, k), idx, bottom, top);
            }
        }
    }

    void emitCell(int code, glm::ivec3 cell, std::size_t idx, SliceCache& bottom, SliceCache& top)
    {
        const CellCase& cases = m_table[code];
        std::uint32_t ids[16];
        std::fill(std::begin(ids), std::end(ids), noVertex);
        const auto edgeVertex = [&](int e) {
            if (ids[e] != noVertex) {
                return ids[e];
            }
            const int c0 = m_table.edges().corners[e][0];
            const glm::ivec3 offset(c0 & 1, (c0 >> 1) & 1, (c0 >> 2) & 1);
            const int axis = e / 4;
            std::uint32_t* slot = nullptr;
            std::uint32_t validFrom = 0;
            if (axis == 2) {
                slot = &m_z[idx + std::size_t(offset.x) + std::size_t(offset.y) * m_px];
                validFrom = m_zValidFrom;
            } else {
                SliceCache& slice = offset.z ? top : bottom;
                std::vector<std::uint32_t>& cache = axis == 0 ? slice.x : slice.y;
                slot = &cache[idx + (axis == 0 ? std::size_t(offset.y) * m_px : std::size_t(offset.x))];
                validFrom = slice.validFrom;
            }
            if (*slot == noVertex || *slot < validFrom) {
                const glm::ivec3 a = cell + offset;
                glm::ivec3 b = a;
                b[axis] += 1;
                const bool aInside = ((code >> c0) & 1) != 0;
                *slot = makeVertex(aInside ? a : b, aInside ? b : a);
            }
            return ids[e] = *slot;
        };
        for (std::size_t l = 0; l < cases.centredLoops.size(); ++l) {
            glm::vec3 position(0.0f), normal(0.0f);
            for (std::uint8_t e : cases.centredLoops[l]) {
                const std::uint32_t v = edgeVertex(e);
                position += m_mesh.positions[v];
                normal += m_mesh.normals[v];
            }
            ids[12 + l] = addVertex(position / float(cases.centredLoops[l].size()), normal);
        }
        for (const auto& t : cases.triangles) {
            const std::uint32_t a = edgeVertex(t[0]), b = edgeVertex(t[1]), c = edgeVertex(t[2]);
            m_mesh.triangles.push_back(m_flip ? glm::uvec3(a, c, b) : glm::uvec3(a, b, c));
        }
    }

    // The vertex on the edge from an inside grid point to an outside one.
    std::uint32_t makeVertex(glm::ivec3 in, glm::ivec3 out)
    {
        const glm::vec3 along = m_grid.linear * glm::vec3(out - in);
        if (!m_grid.contains(out)) {
            // Past the border: close the surface half a voxel outside the data.
            return addVertex(m_grid.origin + m_grid.linear * (glm::vec3(in) + 0.5f * glm::vec3(out - in)),
                             along);
        }
        const float vIn = m_grid.value(in), vOut = m_grid.value(out);
        // Clamped so a voxel exactly at the threshold (common in integer CT) does not
        // give a zero-area triangle. 1% of a voxel keeps the smallest such triangle
        // above what removeDegenerateTriangles drops for a surface up to some 13000
        // voxels across; at 0.1% a surface over 1300 voxels (a fine CBCT) lost its
        // smallest triangles to that check and was no longer closed.
        const float t = std::clamp((m_grid.iso - vIn) / (vOut - vIn), 1e-2f, 1.0f - 1e-2f);
        const glm::vec3 index = glm::vec3(in) + t * glm::vec3(out - in);
        const glm::vec3 gradient = glm::mix(m_grid.gradient(in), m_grid.gradient(out), t);
        const glm::vec3 normal = -(m_grid.gradientToWorld * gradient);
        return addVertex(m_grid.origin + m_grid.linear * index,
                         glm::dot(normal, normal) > 1e-20f ? normal : along);
    }

    std::uint32_t addVertex(glm::vec3 position, glm::vec3 normal)
    {
        m_mesh.positions.push_back(position);
        const float length = glm::length(normal);
        m_mesh.normals.push_back(length > 0.0f ? normal / length : glm::vec3(0.0f, 0.0f, 1.0f));
        return std::uint32_t(m_mesh.positions.size() - 1);
    }

    const Grid& m_grid;
    const CaseTable& m_table;
    bool m_flip;
    std::size_t m_px;
    std::size_t m_sliceSize;
    TriMesh m_mesh;
    std::vector<std::uint32_t> m_z; // vertical edges of the current layer
    std::uint32_t m_zValidFrom = 0;
};

} // namespace

void reserveMesh(TriMesh& mesh, std::size_t triangles, std::size_t vertices)
{
    mesh.triangles.reserve(triangles);
    mesh.positions.reserve(vertices);
    mesh.normals.reserve(vertices);
    adviseHugePages(mesh.triangles.data(), triangles * sizeof(glm::uvec3));
    adviseHugePages(mesh.positions.data(), vertices * sizeof(glm::vec3));
    adviseHugePages(mesh.normals.data(), vertices * sizeof(glm::vec3));
}

Isosurface extractIsosurface(const Volume& volume, const IsosurfaceOptions& options)
{
    const int step = std::max(options.step, 1);
    Grid grid;
    grid.values = volume.values.data();
    grid.n = (volume.dims - 1) / step + 1;
    grid.stride[0] = std::size_t(step);
    grid.stride[1] = std::size_t(step) * std::size_t(volume.dims.x);
    grid.stride[2] = std::size_t(step) * std::size_t(volume.dims.x) * std::size_t(volume.dims.y);
    grid.iso = options.iso;
    grid.linear = volume.linear() * float(step);
    grid.gradientToWorld = glm::transpose(glm::inverse(grid.linear));
    grid.origin = volume.origin;
    const bool flip = glm::determinant(grid.linear) < 0.0f;

    const CaseTable table;
    const int layers = grid.n.z + 1; // from -1 to n.z - 1
    const unsigned hardware = std::max(1u, std::thread::hardware_concurrency());
    const int slabCount =
        std::clamp(options.threads > 0 ? options.threads : int(hardware), 1, std::max(1, layers / 4));
    std::vector<Slab> slabs(static_cast<std::size_t>(slabCount));
    std::atomic<int> layersDone{0};
    runShares(slabs.size(), [&](std::size_t s) {
        const int begin = -1 + layers * int(s) / slabCount;
        const int end = -1 + layers * (int(s) + 1) / slabCount;
        // The first slab reports for all (Progress is told from one thread at a time).
        LayerCount count{layersDone, layers, options.progress, s == 0};
        slabs[s] = SlabExtractor(grid, table, flip).run(begin, end, count);
    });
    Isosurface result;
    if (progressCancelled(options.progress)) {
        result.cancelled = true;
        return result;
    }
    JoinedSurface joined = joinSlabs(slabs, options.keepLargestPiece);
    reportProgress(options.progress, "isosurface", 1.0);
    result.mesh = std::move(joined.mesh);
    result.trianglesExtracted = joined.trianglesExtracted;
    result.pieces = joined.pieces;
    result.piecesDropped = joined.pieces > 1 ? joined.pieces - 1 : 0;
    return result;
}

} // namespace platefit
