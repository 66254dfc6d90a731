// Longest-edge bisection of a surface patch near a level (see patch_refinement.h).
#include "planning/template/patch_refinement.h"

#include <algorithm>
#include <cstdint>
#include <unordered_map>
#include <unordered_set>

#include "mesh/unit_vector.h"
#include "planning/template/detail/mesh_edges.h"

namespace platefit {

namespace {

// Each round halves the edges that are still too long; an edge of 50 mm
// reaches 0.1 mm in 9 rounds, so this only guards against a value that is
// not finite.
constexpr int kMaxRounds = 24;

float edgeLength(const TriMesh& mesh, const glm::uvec3& t, int i)
{
    return glm::length(mesh.positions[t[(i + 1) % 3]] - mesh.positions[t[i]]);
}

// The triangle's longest edge, as the corner it starts from (the first of equals).
int longestEdge(const TriMesh& mesh, const glm::uvec3& t)
{
    int longest = 0;
    for (int i = 1; i < 3; ++i) {
        if (edgeLength(mesh, t, i) > edgeLength(mesh, t, longest)) {
            longest = i;
        }
    }
    return longest;
}

std::uint64_t edgeOf(const glm::uvec3& t, int i) { return undirectedEdgeKey(t[i], t[(i + 1) % 3]); }

// The edges to split this round: the longest of every triangle that is near
// and too long, then, until none is left, the longest of every triangle with
// an edge to split (so each triangle is split across its longest edge first).
std::unordered_set<std::uint64_t> edgesToSplit(const SurfacePatch& patch, float level, float maxEdge)
{
    const TriMesh& mesh = patch.mesh;
    std::unordered_set<std::uint64_t> marked;
    for (const glm::uvec3& t : mesh.triangles) {
        const int longest = longestEdge(mesh, t);
        const float length = edgeLength(mesh, t, longest);
        const float lowest = std::min({patch.values[t.x], patch.values[t.y], patch.values[t.z]});
        if (length > maxEdge && lowest - length < level) {
            marked.insert(edgeOf(t, longest));
        }
    }
    for (bool grew = !marked.empty(); grew;) {
        grew = false;
        for (const glm::uvec3& t : mesh.triangles) {
            const bool touched =
                marked.count(edgeOf(t, 0)) + marked.count(edgeOf(t, 1)) + marked.count(edgeOf(t, 2)) > 0;
            if (touched && marked.insert(edgeOf(t, longestEdge(mesh, t))).second) {
                grew = true;
            }
        }
    }
    return marked;
}

} // namespace

void refineNear(SurfacePatch& patch, const PatchValue& valueAt, float level, float maxEdge)
{
    TriMesh& mesh = patch.mesh;
    for (int round = 0; round < kMaxRounds; ++round) {
        const std::unordered_set<std::uint64_t> marked = edgesToSplit(patch, level, maxEdge);
        if (marked.empty()) {
            return;
        }
        std::unordered_map<std::uint64_t, std::uint32_t> middles;
        auto middle = [&](std::uint32_t a, std::uint32_t b) {
            const auto [found, made] = middles.try_emplace(undirectedEdgeKey(a, b), 0u);
            if (made) {
                found->second = std::uint32_t(mesh.positions.size());
                const glm::vec3 p = 0.5f * (mesh.positions[a] + mesh.positions[b]);
                mesh.positions.push_back(p);
                mesh.normals.push_back(unitOr(mesh.normals[a] + mesh.normals[b], mesh.normals[a]));
                patch.values.push_back(valueAt(p));
            }
            return found->second;
        };
        std::vector<glm::uvec3> split;
        split.reserve(mesh.triangles.size() + 3 * marked.size());
        for (const glm::uvec3& t : mesh.triangles) {
            const int i = longestEdge(mesh, t);
            if (marked.count(edgeOf(t, i)) == 0) {
                split.push_back(t); // none of its edges is marked: the closure marks the longest first
                continue;
            }
            // Across the longest edge a-b from the corner o opposite it, then
            // each half across its other marked edge.
            const std::uint32_t a = t[i], b = t[(i + 1) % 3], o = t[(i + 2) % 3];
            const std::uint32_t m = middle(a, b);
            if (marked.count(undirectedEdgeKey(o, a)) != 0) {
                const std::uint32_t q = middle(o, a);
                split.push_back({a, m, q});
                split.push_back({m, o, q});
            } else {
                split.push_back({a, m, o});
            }
            if (marked.count(undirectedEdgeKey(b, o)) != 0) {
                const std::uint32_t r = middle(b, o);
                split.push_back({m, b, r});
                split.push_back({m, r, o});
            } else {
                split.push_back({m, b, o});
            }
        }
        mesh.triangles = std::move(split);
    }
}

} // namespace platefit
