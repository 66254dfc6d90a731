// TriMesh basics: bounds, normals and clean-up (welding: weld.cpp).
#include "mesh/tri_mesh.h"

#include <algorithm>
#include <cstdint>
#include <limits>
#include <mutex>

#include "core/page_prefault.h"
#include "core/parallel_shares.h"

namespace platefit {

namespace {

// Below this many triangles a pass is not worth a thread of its own.
constexpr std::size_t kMinTrianglesPerShare = 100000;

// The shares of a pass over the mesh, each owning a run of vertex indices
// [begin, end): job(begin, end) reads every triangle and writes only what
// belongs to its own vertices, so the shares never write the same place and
// each vertex sees its triangles in order (the same sums as one pass). A
// welded mesh numbers its vertices by first use, so each share does the
// triangles of one part of the file, and skips the rest at little cost.
template <class Job> void forVertexShares(const TriMesh& mesh, const Job& job)
{
    const std::size_t vertices = mesh.positions.size();
    const std::size_t shares = sharesFor(mesh.triangles.size(), kMinTrianglesPerShare);
    runShares(shares, [&](std::size_t k) {
        job(static_cast<std::uint32_t>(shareStart(vertices, k, shares)),
            static_cast<std::uint32_t>(shareStart(vertices, k + 1, shares)));
    });
}

// Whether v is in [begin, end), in one comparison.
bool owns(std::uint32_t begin, std::uint32_t end, std::uint32_t v) { return v - begin < end - begin; }

} // namespace

Box boundingBox(const TriMesh& mesh)
{
    Box box = Box::none();
    if (mesh.triangles.empty()) {
        for (const glm::vec3& p : mesh.positions) {
            box.include(p);
        }
        return mesh.positions.empty() ? Box{} : box;
    }
    // Only positions a triangle uses count. They are marked first (a byte per
    // position, small enough to stay in cache) and then read in order: reading
    // them through the triangles instead is a cache miss a corner on a large mesh.
    std::vector<std::uint8_t> used(mesh.positions.size(), 0);
    std::mutex joining;
    forVertexShares(mesh, [&](std::uint32_t begin, std::uint32_t end) {
        for (const glm::uvec3& t : mesh.triangles) {
            for (int k = 0; k < 3; ++k) {
                if (owns(begin, end, t[k])) {
                    used[t[k]] = 1;
                }
            }
        }
        Box share = Box::none();
        bool any = false;
        for (std::uint32_t i = begin; i < end; ++i) {
            if (used[i]) {
                share.include(mesh.positions[i]);
                any = true;
            }
        }
        if (any) {
            const std::lock_guard lock(joining);
            box.include(share);
        }
    });
    return box;
}

glm::vec3 triangleAreaNormal(const TriMesh& mesh, std::size_t t)
{
    const glm::uvec3& tri = mesh.triangles[t];
    return doubleAreaVector(mesh.positions[tri.x], mesh.positions[tri.y], mesh.positions[tri.z]);
}

void computeVertexNormals(TriMesh& mesh)
{
    std::vector<glm::vec3> sum;
    reservePrefaulted(sum, mesh.positions.size());
    sum.resize(mesh.positions.size());
    forVertexShares(mesh, [&](std::uint32_t begin, std::uint32_t end) {
        std::fill(sum.begin() + begin, sum.begin() + end, glm::vec3(0.0f));
        const std::size_t count = mesh.triangles.size();
        for (std::size_t t = 0; t < count; ++t) {
            // A corner can be far from the vertices just used (one in five on a
            // subdivided skull): its position and sum are fetched ahead.
            constexpr std::size_t kAhead = 16;
            if (t + kAhead < count && owns(begin, end, mesh.triangles[t + kAhead].x)) {
                for (int k = 0; k < 3; ++k) {
                    const std::uint32_t v = mesh.triangles[t + kAhead][k];
                    __builtin_prefetch(&mesh.positions[v]);
                    __builtin_prefetch(&sum[v], 1);
                }
            }
            const glm::uvec3& tri = mesh.triangles[t];
            const bool x = owns(begin, end, tri.x), y = owns(begin, end, tri.y), z = owns(begin, end, tri.z);
            if (!(x || y || z)) {
                continue;
            }
            const glm::vec3 n = triangleAreaNormal(mesh, t);
            if (x) {
                sum[tri.x] += n;
            }
            if (y) {
                sum[tri.y] += n;
            }
            if (z) {
                sum[tri.z] += n;
            }
        }
        for (std::uint32_t v = begin; v < end; ++v) {
            sum[v] = unitOrUp(sum[v]);
        }
    });
    mesh.normals = std::move(sum);
}

std::size_t removeDegenerateTriangles(TriMesh& mesh, const MeshExtent& extent)
{
    // Relative to the mesh's size so the test means the same in any unit.
    const float scale = std::max(extent.bounds.diagonal(), 1e-30f);
    const float minDoubleArea = 1e-12f * scale * scale;
    if (extent.smallestDoubleArea > minDoubleArea) {
        return 0;
    }
    // Each share keeps its triangles at the front of its own run of them; the
    // runs are then closed up in order.
    std::vector<glm::uvec3>& triangles = mesh.triangles;
    const std::size_t count = triangles.size();
    const std::size_t shares = sharesFor(count, kMinTrianglesPerShare);
    std::vector<std::size_t> kept(shares);
    runShares(shares, [&](std::size_t k) {
        const std::size_t begin = shareStart(count, k, shares);
        std::size_t next = begin;
        for (std::size_t t = begin; t < shareStart(count, k + 1, shares); ++t) {
            const glm::uvec3 tri = triangles[t];
            const bool repeats = tri.x == tri.y || tri.y == tri.z || tri.x == tri.z;
            if (!repeats && glm::length(triangleAreaNormal(mesh, t)) > minDoubleArea) {
                triangles[next++] = tri;
            }
        }
        kept[k] = next - begin;
    });
    std::size_t end = 0;
    for (std::size_t k = 0; k < shares; ++k) {
        const auto run = triangles.begin() + static_cast<std::ptrdiff_t>(shareStart(count, k, shares));
        std::copy(run, run + static_cast<std::ptrdiff_t>(kept[k]),
                  triangles.begin() + static_cast<std::ptrdiff_t>(end));
        end += kept[k];
    }
    const std::size_t removed = count - end;
    triangles.resize(end);
    return removed;
}

void appendMesh(TriMesh& a, const TriMesh& b)
{
    const auto offset = static_cast<std::uint32_t>(a.positions.size());
    const bool keepNormals = a.normals.size() == a.positions.size() && b.normals.size() == b.positions.size();
    a.positions.insert(a.positions.end(), b.positions.begin(), b.positions.end());
    if (keepNormals) {
        a.normals.insert(a.normals.end(), b.normals.begin(), b.normals.end());
    } else {
        a.normals.clear();
    }
    for (const glm::uvec3& t : b.triangles) {
        a.triangles.push_back(t + glm::uvec3(offset));
    }
}

void scaleMesh(TriMesh& mesh, float factor)
{
    for (glm::vec3& p : mesh.positions) {
        p *= factor;
    }
}

} // namespace platefit
