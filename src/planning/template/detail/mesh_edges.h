// The edges of a triangle mesh, for the template room: an edge as one number,
// either way round (undirected) or as it runs (directed), and the outline's
// edges, those of one triangle only, in the direction that triangle runs them.
#pragma once

#include <algorithm>
#include <cstdint>
#include <unordered_set>
#include <utility>
#include <vector>

#include "mesh/tri_mesh.h"

namespace platefit {

inline std::uint64_t undirectedEdgeKey(std::uint32_t a, std::uint32_t b)
{
    return (std::uint64_t(std::min(a, b)) << 32) | std::max(a, b);
}

inline std::uint64_t directedEdgeKey(std::uint32_t from, std::uint32_t to)
{
    return (std::uint64_t(from) << 32) | to;
}

// Each edge no triangle runs the other way, as (from, to).
inline std::vector<std::pair<std::uint32_t, std::uint32_t>> outlineEdges(const TriMesh& mesh)
{
    std::unordered_set<std::uint64_t> edges;
    for (const glm::uvec3& t : mesh.triangles) {
        for (int i = 0; i < 3; ++i) {
            edges.insert(directedEdgeKey(t[i], t[(i + 1) % 3]));
        }
    }
    std::vector<std::pair<std::uint32_t, std::uint32_t>> outline;
    for (const std::uint64_t edge : edges) {
        const auto from = std::uint32_t(edge >> 32), to = std::uint32_t(edge);
        if (edges.count(directedEdgeKey(to, from)) == 0) {
            outline.emplace_back(from, to);
        }
    }
    return outline;
}

} // namespace platefit
