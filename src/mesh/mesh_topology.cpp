// Edge-based topology checks of triangle meshes.
#include "mesh/mesh_topology.h"

#include "mesh/disjoint_sets.h"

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

// A triangle's edge as seen from its lower vertex: the other vertex, whether the
// triangle walks it upward, and the triangle.
struct HalfEdge {
    std::uint32_t high;
    bool forward; // the triangle walks low -> high
    std::uint32_t triangle;
};

} // namespace

ShellCheck checkShell(const TriMesh& mesh)
{
    ShellCheck check;
    check.volume = signedVolume(mesh);

    // The half-edges grouped by their lower vertex (a counting sort: a shell
    // checked on every plate built cannot wait for a comparison sort), each
    // group then in order of the upper vertex; so edges come ordered by
    // (low, high) and an edge's half-edges are neighbours.
    const std::size_t vertices = mesh.positions.size();
    std::vector<std::uint32_t> groupStart(vertices + 1, 0);
    for (const glm::uvec3& tri : mesh.triangles) {
        for (int k = 0; k < 3; ++k) {
            ++groupStart[std::min(tri[k], tri[(k + 1) % 3]) + 1];
        }
    }
    for (std::size_t v = 0; v < vertices; ++v) {
        groupStart[v + 1] += groupStart[v];
    }
    std::vector<HalfEdge> halfEdges(mesh.triangles.size() * 3);
    std::vector<std::uint32_t> fill(groupStart.begin(), groupStart.end() - 1);
    for (std::uint32_t t = 0; t < mesh.triangles.size(); ++t) {
        const glm::uvec3& tri = mesh.triangles[t];
        for (int k = 0; k < 3; ++k) {
            const std::uint32_t a = tri[k];
            const std::uint32_t b = tri[(k + 1) % 3];
            halfEdges[fill[std::min(a, b)]++] = {std::max(a, b), a < b, t};
        }
    }

    DisjointSets pieces(mesh.triangles.size());
    for (std::uint32_t low = 0; low < vertices; ++low) {
        const auto first = halfEdges.begin() + groupStart[low],
                   last = halfEdges.begin() + groupStart[low + 1];
        // A vertex has a handful of edges: an insertion sort is the quickest.
        for (auto i = first; i != last; ++i) {
            for (auto j = i; j != first && (j - 1)->high > j->high; --j) {
                std::iter_swap(j - 1, j);
            }
        }
        for (auto i = first; i != last;) {
            auto j = i + 1;
            while (j != last && j->high == i->high) {
                ++j;
            }
            const auto count = j - i;
            ++check.edges;
            // The edge of a good shell first: two triangles walking it opposite ways.
            if (count != 2 || i->forward == (i + 1)->forward) {
                if (check.boundaryEdges + check.nonManifoldEdges + check.misorientedEdges == 0) {
                    check.badEdgeFrom = low;
                    check.badEdgeTo = i->high;
                }
                ++(count == 1  ? check.boundaryEdges
                   : count > 2 ? check.nonManifoldEdges
                               : check.misorientedEdges);
            }
            for (auto k = i + 1; k != j; ++k) {
                pieces.unite(k->triangle, i->triangle);
            }
            i = j;
        }
    }

    std::vector<bool> used(mesh.positions.size(), false);
    for (const glm::uvec3& t : mesh.triangles) {
        used[t.x] = used[t.y] = used[t.z] = true;
    }
    const auto usedVertices = static_cast<long>(std::count(used.begin(), used.end(), true));
    check.eulerCharacteristic =
        usedVertices - static_cast<long>(check.edges) + static_cast<long>(mesh.triangles.size());
    const std::uint32_t firstPiece = mesh.triangles.empty() ? 0 : pieces.find(0);
    for (std::uint32_t t = 0; t < mesh.triangles.size(); ++t) {
        const std::uint32_t piece = pieces.find(t);
        check.components += piece == t;
        if (check.strayTriangle == 0 && piece != firstPiece) {
            check.strayTriangle = t;
        }
    }
    return check;
}

} // namespace platefit
