// Joining the slabs (see isosurface_slabs.h). Each slab finds the vertices it
// shares with the previous one and its own pieces on its own thread; the pieces
// are merged across slabs where they meet (only the shared vertices, on one
// thread); then each slab numbers what it keeps and copies it into its place in
// the one output mesh, again on its own thread. So the output is written once,
// and the work of keeping the largest piece is split like the extraction.
#include <algorithm>
#include <optional>

#include "mesh/disjoint_sets.h"
#include "volume/detail/isosurface_slabs.h"

namespace platefit {

namespace {

struct SlabJoin {
    std::vector<std::uint32_t> sharedWith; // local vertex -> the previous slab's, or noVertex
    std::optional<DisjointSets> pieces;    // the slab's own pieces, when the largest is kept
    std::vector<std::uint32_t> triangles;  // per local root: how many triangles its piece has here
    std::vector<std::uint8_t> keep;        // per local root: the piece is kept
    std::vector<std::uint32_t> rank;       // per kept new vertex: its place among the slab's (else noVertex)
    std::size_t keptVertices = 0, keptTriangles = 0;
    std::size_t vertexOffset = 0, triangleOffset = 0;
};

void findShared(const Slab& slab, const Slab& previous, SlabJoin& join)
{
    join.sharedWith.assign(slab.mesh.positions.size(), noVertex);
    for (const auto& [mine, theirs] :
         {std::pair{&slab.first.x, &previous.last.x}, std::pair{&slab.first.y, &previous.last.y}}) {
        for (std::size_t q = 0; q < mine->size(); ++q) {
            if ((*mine)[q] != noVertex && (*theirs)[q] != noVertex) {
                join.sharedWith[(*mine)[q]] = (*theirs)[q];
            }
        }
    }
}

void findOwnPieces(const Slab& slab, SlabJoin& join)
{
    join.pieces.emplace(slab.mesh.positions.size());
    for (const glm::uvec3& t : slab.mesh.triangles) {
        join.pieces->unite(t.x, t.y);
        join.pieces->unite(t.x, t.z);
    }
    join.triangles.assign(slab.mesh.positions.size(), 0);
    for (const glm::uvec3& t : slab.mesh.triangles) {
        ++join.triangles[join.pieces->find(t.x)];
    }
}

// Merges the slabs' pieces where slabs meet and keeps the one with the most
// triangles overall; returns how many pieces there are.
std::size_t keepLargestAcrossSlabs(std::vector<Slab>& slabs, std::vector<SlabJoin>& joins)
{
    std::vector<std::size_t> base(slabs.size() + 1, 0);
    for (std::size_t s = 0; s < slabs.size(); ++s) {
        base[s + 1] = base[s] + slabs[s].mesh.positions.size();
    }
    DisjointSets global(base.back());
    for (std::size_t s = 1; s < slabs.size(); ++s) {
        const std::vector<std::uint32_t>& shared = joins[s].sharedWith;
        for (std::size_t v = 0; v < shared.size(); ++v) {
            if (shared[v] != noVertex) {
                global.unite(std::uint32_t(base[s] + joins[s].pieces->find(std::uint32_t(v))),
                             std::uint32_t(base[s - 1] + joins[s - 1].pieces->find(shared[v])));
            }
        }
    }
    std::vector<std::uint64_t> triangles(base.back(), 0);
    for (std::size_t s = 0; s < slabs.size(); ++s) {
        for (std::size_t r = 0; r < joins[s].triangles.size(); ++r) {
            if (joins[s].triangles[r] > 0) {
                triangles[global.find(std::uint32_t(base[s] + r))] += joins[s].triangles[r];
            }
        }
    }
    std::size_t pieces = 0;
    std::uint32_t largest = 0;
    for (std::uint32_t g = 0; g < triangles.size(); ++g) {
        pieces += triangles[g] > 0 ? 1 : 0;
        largest = triangles[g] > triangles[largest] ? g : largest;
    }
    for (std::size_t s = 0; s < slabs.size(); ++s) {
        SlabJoin& join = joins[s];
        join.keep.assign(join.triangles.size(), 0);
        for (std::size_t r = 0; r < join.triangles.size(); ++r) {
            join.keep[r] = join.triangles[r] > 0 && global.find(std::uint32_t(base[s] + r)) == largest;
        }
    }
    return pieces;
}

bool kept(SlabJoin& join, std::uint32_t v)
{
    return join.keep.empty() || join.keep[join.pieces->find(v)] != 0;
}

// Numbers the slab's kept vertices that are not the previous slab's, and counts its kept triangles.
void rankKept(const Slab& slab, SlabJoin& join)
{
    const std::size_t count = slab.mesh.positions.size();
    join.rank.assign(count, noVertex);
    for (std::uint32_t v = 0; v < count; ++v) {
        const bool shared = !join.sharedWith.empty() && join.sharedWith[v] != noVertex;
        if (!shared && kept(join, v)) {
            join.rank[v] = std::uint32_t(join.keptVertices++);
        }
    }
    for (const glm::uvec3& t : slab.mesh.triangles) {
        join.keptTriangles += kept(join, t.x) ? 1 : 0;
    }
}

void copyKept(const Slab& slab, SlabJoin& join, const SlabJoin* previous, TriMesh& into)
{
    for (std::size_t v = 0; v < join.rank.size(); ++v) {
        if (join.rank[v] != noVertex) {
            into.positions[join.vertexOffset + join.rank[v]] = slab.mesh.positions[v];
            into.normals[join.vertexOffset + join.rank[v]] = slab.mesh.normals[v];
        }
    }
    const auto joined = [&](std::uint32_t v) {
        if (join.rank[v] != noVertex) {
            return std::uint32_t(join.vertexOffset + join.rank[v]);
        }
        const std::uint32_t theirs = join.sharedWith[v]; // a kept shared vertex: the previous slab's own
        return std::uint32_t(previous->vertexOffset + previous->rank[theirs]);
    };
    std::size_t at = join.triangleOffset;
    for (const glm::uvec3& t : slab.mesh.triangles) {
        if (kept(join, t.x)) {
            into.triangles[at++] = {joined(t.x), joined(t.y), joined(t.z)};
        }
    }
}

} // namespace

JoinedSurface joinSlabs(std::vector<Slab>& slabs, bool keepLargestPiece)
{
    JoinedSurface joined;
    for (const Slab& slab : slabs) {
        joined.trianglesExtracted += slab.mesh.triangles.size();
    }
    std::vector<SlabJoin> joins(slabs.size());
    runShares(slabs.size(), [&](std::size_t s) {
        if (s > 0) {
            findShared(slabs[s], slabs[s - 1], joins[s]);
        }
        if (keepLargestPiece) {
            findOwnPieces(slabs[s], joins[s]);
        }
    });
    if (keepLargestPiece) {
        joined.pieces = keepLargestAcrossSlabs(slabs, joins);
    }
    if (slabs.size() == 1 && joined.pieces <= 1) {
        joined.mesh = std::move(slabs[0].mesh); // nothing to join or drop
        return joined;
    }
    runShares(slabs.size(), [&](std::size_t s) { rankKept(slabs[s], joins[s]); });
    std::size_t vertices = 0, triangles = 0;
    for (SlabJoin& join : joins) {
        join.vertexOffset = vertices;
        join.triangleOffset = triangles;
        vertices += join.keptVertices;
        triangles += join.keptTriangles;
    }
    reserveMesh(joined.mesh, triangles, vertices); // in huge pages: a page fault per 2 MB, not per 4 KB
    joined.mesh.positions.resize(vertices);
    joined.mesh.normals.resize(vertices);
    joined.mesh.triangles.resize(triangles);
    runShares(slabs.size(), [&](std::size_t s) {
        copyKept(slabs[s], joins[s], s > 0 ? &joins[s - 1] : nullptr, joined.mesh);
    });
    for (Slab& slab : slabs) {
        slab = Slab{};
    }
    return joined;
}

} // namespace platefit
