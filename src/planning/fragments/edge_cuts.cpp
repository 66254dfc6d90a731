// Splitting the mesh along the edges a cut passes through (see edge_cuts.h).
#include "planning/fragments/detail/edge_cuts.h"

#include <algorithm>
#include <unordered_map>
#include <utility>
#include <vector>

#include "mesh/disjoint_sets.h"

namespace platefit {

std::uint64_t edgeKey(std::uint32_t a, std::uint32_t b)
{
    return (std::uint64_t(std::min(a, b)) << 32) | std::max(a, b);
}

namespace {

int cutEdgesOf(const TriMesh& mesh, std::uint32_t t, const EdgeCuts& cuts)
{
    int count = 0;
    for (int k = 0; k < 3; ++k) {
        const auto it = cuts.find(edgeKey(mesh.triangles[t][k], mesh.triangles[t][(k + 1) % 3]));
        count += it != cuts.end() && it->second.cut ? 1 : 0;
    }
    return count;
}

// The two copies of every cut's new vertex, appended to the mesh.
void addCutVertices(TriMesh& mesh, EdgeCuts& cuts)
{
    const bool withNormals = mesh.normals.size() == mesh.positions.size();
    std::vector<std::pair<std::uint64_t, EdgeCut*>> ordered;
    for (auto& [key, cut] : cuts) {
        if (cut.cut) {
            ordered.emplace_back(key, &cut);
        }
    }
    std::sort(ordered.begin(), ordered.end()); // the same mesh numbers its new vertices the same way
    for (auto& [key, cut] : ordered) {
        const std::uint32_t low = std::uint32_t(key >> 32), high = std::uint32_t(key & 0xffffffffu);
        const glm::vec3 point = cutPoint(mesh, key, *cut);
        cut->lowCopy = std::uint32_t(mesh.positions.size());
        cut->highCopy = cut->lowCopy + 1;
        mesh.positions.push_back(point);
        mesh.positions.push_back(point);
        if (withNormals) {
            const glm::vec3 normal = unitOrUp(glm::mix(mesh.normals[low], mesh.normals[high], cut->share));
            mesh.normals.push_back(normal);
            mesh.normals.push_back(normal);
        }
    }
}

// The copy of edge (from, to)'s new vertex on from's side.
std::uint32_t copyOnSideOf(const EdgeCuts& cuts, std::uint32_t from, std::uint32_t to)
{
    const EdgeCut& cut = cuts.at(edgeKey(from, to));
    return from < to ? cut.lowCopy : cut.highCopy;
}

bool isCut(const EdgeCuts& cuts, std::uint32_t a, std::uint32_t b)
{
    const auto it = cuts.find(edgeKey(a, b));
    return it != cuts.end() && it->second.cut;
}

// The triangles of the mesh with each cut one split in three, in place: the
// corner the cut isolates as one, the rest as two, both turning as it did.
std::vector<glm::uvec3> splitTriangles(const TriMesh& mesh, const EdgeCuts& cuts)
{
    std::vector<glm::uvec3> out;
    out.reserve(mesh.triangles.size() + 2 * cuts.size());
    for (const glm::uvec3& tri : mesh.triangles) {
        int lone = -1;
        for (int k = 0; k < 3; ++k) {
            const std::uint32_t corner = tri[k];
            if (isCut(cuts, corner, tri[(k + 1) % 3]) && isCut(cuts, corner, tri[(k + 2) % 3])) {
                lone = k;
            }
        }
        if (lone < 0) {
            out.push_back(tri);
            continue;
        }
        const std::uint32_t i0 = tri[lone], i1 = tri[(lone + 1) % 3], i2 = tri[(lone + 2) % 3];
        out.emplace_back(i0, copyOnSideOf(cuts, i0, i1), copyOnSideOf(cuts, i0, i2));
        const std::uint32_t near1 = copyOnSideOf(cuts, i1, i0), near2 = copyOnSideOf(cuts, i2, i0);
        out.emplace_back(near1, i1, i2);
        out.emplace_back(near1, i2, near2);
    }
    return out;
}

} // namespace

glm::vec3 cutPoint(const TriMesh& mesh, std::uint64_t key, const EdgeCut& cut)
{
    const std::uint32_t low = std::uint32_t(key >> 32), high = std::uint32_t(key & 0xffffffffu);
    return glm::mix(mesh.positions[low], mesh.positions[high], cut.share);
}

std::vector<std::vector<LoopEdge>> cutLoops(const TriMesh& mesh, const EdgeCuts& cuts)
{
    std::unordered_map<std::uint64_t, std::uint32_t> indexOf;
    std::vector<LoopEdge> edges;
    std::vector<std::pair<std::uint32_t, std::uint32_t>> joined;
    std::vector<std::uint32_t> inTriangle;
    for (std::uint32_t t = 0; t < mesh.triangles.size(); ++t) {
        inTriangle.clear();
        for (int k = 0; k < 3; ++k) {
            const std::uint64_t key = edgeKey(mesh.triangles[t][k], mesh.triangles[t][(k + 1) % 3]);
            const auto cut = cuts.find(key);
            if (cut == cuts.end() || !cut->second.cut) {
                continue;
            }
            const auto [it, added] = indexOf.emplace(key, std::uint32_t(edges.size()));
            if (added) {
                edges.push_back({key, t});
            }
            inTriangle.push_back(it->second);
        }
        for (std::size_t i = 1; i < inTriangle.size(); ++i) {
            joined.emplace_back(inTriangle[0], inTriangle[i]);
        }
    }
    DisjointSets sets(edges.size());
    for (const auto& [a, b] : joined) {
        sets.unite(a, b);
    }
    std::unordered_map<std::uint32_t, std::size_t> loopOf;
    std::vector<std::vector<LoopEdge>> loops;
    for (std::uint32_t i = 0; i < edges.size(); ++i) {
        const auto [it, added] = loopOf.emplace(sets.find(i), loops.size());
        if (added) {
            loops.emplace_back();
        }
        loops[it->second].push_back(edges[i]);
    }
    return loops;
}

void keepSplittableCuts(const TriMesh& mesh, EdgeCuts& cuts)
{
    for (bool changed = true; changed;) {
        changed = false;
        for (std::uint32_t t = 0; t < mesh.triangles.size(); ++t) {
            const int count = cutEdgesOf(mesh, t, cuts);
            if (count == 0 || count == 2) {
                continue;
            }
            for (int k = 0; k < 3; ++k) {
                const auto it = cuts.find(edgeKey(mesh.triangles[t][k], mesh.triangles[t][(k + 1) % 3]));
                if (it != cuts.end()) {
                    it->second.cut = false;
                }
            }
            changed = true;
        }
    }
}

void splitAlongCuts(TriMesh& mesh, EdgeCuts& cuts)
{
    addCutVertices(mesh, cuts);
    mesh.triangles = splitTriangles(mesh, cuts);
}

} // namespace platefit
