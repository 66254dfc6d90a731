// Edge-based topology checks of triangle meshes.
#include "geometry/mesh_topology.h"

#include "geometry/disjoint_sets.h"

#include <algorithm>
#include <cstdint>
#include <vector>

namespace platefit {

double signedVolume(const TriMesh& mesh)
{
    double sum = 0.0;
    for (const glm::uvec3& t : mesh.triangles) {
        const glm::dvec3 a = mesh.positions[t.x];
        const glm::dvec3 b = mesh.positions[t.y];
        const glm::dvec3 c = mesh.positions[t.z];
        sum += glm::dot(a, glm::cross(b, c));
    }
    return sum / 6.0;
}

namespace {

struct HalfEdge {
    std::uint32_t low, high; // vertex indices, low < high
    bool forward;            // the triangle walks low -> high
    std::uint32_t triangle;
};

} // namespace

ShellCheck checkShell(const TriMesh& mesh)
{
    ShellCheck check;
    check.volume = signedVolume(mesh);

    std::vector<HalfEdge> halfEdges;
    halfEdges.reserve(mesh.triangles.size() * 3);
    for (std::uint32_t t = 0; t < mesh.triangles.size(); ++t) {
        const glm::uvec3& tri = mesh.triangles[t];
        for (int k = 0; k < 3; ++k) {
            const std::uint32_t a = tri[k];
            const std::uint32_t b = tri[(k + 1) % 3];
            halfEdges.push_back({std::min(a, b), std::max(a, b), a < b, t});
        }
    }
    std::sort(halfEdges.begin(), halfEdges.end(), [](const HalfEdge& x, const HalfEdge& y) {
        return x.low != y.low ? x.low < y.low : x.high < y.high;
    });

    DisjointSets pieces(mesh.triangles.size());
    for (std::size_t i = 0; i < halfEdges.size();) {
        std::size_t j = i + 1;
        while (j < halfEdges.size() && halfEdges[j].low == halfEdges[i].low &&
               halfEdges[j].high == halfEdges[i].high) {
            ++j;
        }
        const std::size_t count = j - i;
        ++check.edges;
        if (count == 1) {
            ++check.boundaryEdges;
        } else if (count > 2) {
            ++check.nonManifoldEdges;
        } else if (halfEdges[i].forward == halfEdges[i + 1].forward) {
            ++check.misorientedEdges;
        }
        for (std::size_t k = i + 1; k < j; ++k) {
            pieces.unite(halfEdges[k].triangle, halfEdges[i].triangle);
        }
        i = j;
    }

    std::vector<bool> used(mesh.positions.size(), false);
    for (const glm::uvec3& t : mesh.triangles) {
        used[t.x] = used[t.y] = used[t.z] = true;
    }
    const auto vertices = static_cast<long>(std::count(used.begin(), used.end(), true));
    check.eulerCharacteristic =
        vertices - static_cast<long>(check.edges) + static_cast<long>(mesh.triangles.size());
    for (std::uint32_t t = 0; t < mesh.triangles.size(); ++t) {
        if (pieces.find(t) == t) {
            ++check.components;
        }
    }
    return check;
}

} // namespace platefit
