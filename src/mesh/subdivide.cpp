// Midpoint subdivision (see subdivide.h).
#include "mesh/subdivide.h"

#include <algorithm>
#include <cstdint>
#include <unordered_map>

namespace platefit {

namespace {

TriMesh subdivideOnce(const TriMesh& mesh)
{
    TriMesh out;
    out.positions = mesh.positions;
    out.positions.reserve(mesh.positions.size() + mesh.triangles.size() * 3 / 2 + 3);
    out.triangles.reserve(mesh.triangles.size() * 4);
    // One midpoint per undirected edge, keyed by its two vertex indices.
    std::unordered_map<std::uint64_t, std::uint32_t> midpoints;
    midpoints.reserve(mesh.triangles.size() * 2);
    const auto midpoint = [&](std::uint32_t a, std::uint32_t b) {
        const std::uint64_t key = (std::uint64_t{std::min(a, b)} << 32) | std::max(a, b);
        const auto [it, inserted] =
            midpoints.try_emplace(key, static_cast<std::uint32_t>(out.positions.size()));
        if (inserted) {
            out.positions.push_back(0.5f * (mesh.positions[a] + mesh.positions[b]));
        }
        return it->second;
    };
    for (const glm::uvec3& t : mesh.triangles) {
        const std::uint32_t ab = midpoint(t.x, t.y);
        const std::uint32_t bc = midpoint(t.y, t.z);
        const std::uint32_t ca = midpoint(t.z, t.x);
        out.triangles.push_back({t.x, ab, ca});
        out.triangles.push_back({ab, t.y, bc});
        out.triangles.push_back({ca, bc, t.z});
        out.triangles.push_back({ab, bc, ca});
    }
    return out;
}

} // namespace

TriMesh subdivideMidpoint(const TriMesh& mesh, int times)
{
    TriMesh result{mesh.positions, mesh.triangles, {}};
    for (int i = 0; i < times; ++i) {
        result = subdivideOnce(result);
    }
    return result;
}

} // namespace platefit
