// Connected pieces of an extracted surface: keeping the largest removes the
// speckle (noise voxels above the threshold) and loose fragments of a scan.
#include <algorithm>
#include <cstdint>
#include <numeric>
#include <vector>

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

// Labels each triangle with its piece (connected through shared vertices), by a
// flood over the triangles around each vertex. Returns the number of pieces.
std::uint32_t labelPieces(const TriMesh& mesh, std::vector<std::uint32_t>& piece)
{
    // Triangles around each vertex, packed: around[first[v] .. first[v + 1]).
    std::vector<std::uint32_t> first(mesh.positions.size() + 1, 0);
    for (const glm::uvec3& t : mesh.triangles) {
        ++first[t.x + 1];
        ++first[t.y + 1];
        ++first[t.z + 1];
    }
    std::partial_sum(first.begin(), first.end(), first.begin());
    std::vector<std::uint32_t> around(first.back());
    std::vector<std::uint32_t> fill(first.begin(), first.end() - 1);
    for (std::uint32_t t = 0; t < mesh.triangles.size(); ++t) {
        for (int k = 0; k < 3; ++k) {
            around[fill[mesh.triangles[t][k]]++] = t;
        }
    }
    piece.assign(mesh.triangles.size(), noVertex);
    std::vector<std::uint32_t> stack;
    std::uint32_t pieces = 0;
    for (std::uint32_t seed = 0; seed < mesh.triangles.size(); ++seed) {
        if (piece[seed] != noVertex) {
            continue;
        }
        piece[seed] = pieces;
        stack.push_back(seed);
        while (!stack.empty()) {
            const std::uint32_t t = stack.back();
            stack.pop_back();
            for (int k = 0; k < 3; ++k) {
                const std::uint32_t v = mesh.triangles[t][k];
                for (std::uint32_t a = first[v]; a < first[v + 1]; ++a) {
                    if (piece[around[a]] == noVertex) {
                        piece[around[a]] = pieces;
                        stack.push_back(around[a]);
                    }
                }
            }
        }
        ++pieces;
    }
    return pieces;
}

} // namespace

std::size_t keepLargestPiece(TriMesh& mesh)
{
    std::vector<std::uint32_t> piece;
    const std::uint32_t pieces = labelPieces(mesh, piece);
    if (pieces <= 1) {
        return pieces;
    }
    std::vector<std::size_t> count(pieces, 0);
    for (const std::uint32_t p : piece) {
        ++count[p];
    }
    const std::uint32_t largest = std::uint32_t(std::max_element(count.begin(), count.end()) - count.begin());
    std::size_t kept = 0;
    for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
        if (piece[t] == largest) {
            mesh.triangles[kept++] = mesh.triangles[t];
        }
    }
    mesh.triangles.resize(kept);
    dropUnusedVertices(mesh);
    return pieces;
}

} // namespace platefit
