// Connected pieces of an extracted surface: keeping the largest removes the
// speckle (noise voxels above the threshold) and loose fragments of a scan.
#include <algorithm>
#include <cstdint>
#include <vector>

#include "geometry/disjoint_sets.h"
#include "geometry/isosurface.h"

namespace platefit {

namespace {

constexpr std::uint32_t noVertex = 0xffffffffu;

// Drops vertices no triangle uses, keeping the order of the rest.
void dropUnusedVertices(TriMesh& mesh)
{
    std::vector<std::uint32_t> remap(mesh.positions.size(), noVertex);
    for (const glm::uvec3& t : mesh.triangles) {
        remap[t.x] = remap[t.y] = remap[t.z] = 0;
    }
    std::uint32_t next = 0;
    for (std::size_t v = 0; v < remap.size(); ++v) {
        if (remap[v] != noVertex) {
            remap[v] = next;
            mesh.positions[next] = mesh.positions[v];
            if (!mesh.normals.empty()) {
                mesh.normals[next] = mesh.normals[v];
            }
            ++next;
        }
    }
    mesh.positions.resize(next);
    if (!mesh.normals.empty()) {
        mesh.normals.resize(next);
    }
    for (glm::uvec3& t : mesh.triangles) {
        t = glm::uvec3(remap[t.x], remap[t.y], remap[t.z]);
    }
}

} // namespace

std::size_t keepLargestPiece(TriMesh& mesh)
{
    DisjointSets sets(mesh.positions.size());
    for (const glm::uvec3& t : mesh.triangles) {
        sets.unite(t.x, t.y);
        sets.unite(t.x, t.z);
    }
    std::vector<std::uint32_t> count(mesh.positions.size(), 0);
    std::size_t pieces = 0;
    for (const glm::uvec3& t : mesh.triangles) {
        pieces += count[sets.find(t.x)]++ == 0 ? 1 : 0;
    }
    if (pieces <= 1) {
        return pieces;
    }
    const std::uint32_t largest = std::uint32_t(std::max_element(count.begin(), count.end()) - count.begin());
    std::erase_if(mesh.triangles, [&](const glm::uvec3& t) { return sets.find(t.x) != largest; });
    dropUnusedVertices(mesh);
    return pieces;
}

} // namespace platefit
