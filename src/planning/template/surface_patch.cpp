// Cutting a surface patch along a level of its values (see surface_patch.h).
#include "planning/template/surface_patch.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <unordered_map>
#include <unordered_set>

#include "mesh/disjoint_sets.h"
#include "mesh/unit_vector.h"
#include "planning/template/detail/mesh_edges.h"

namespace platefit {

namespace {

// Values closer to a level than this are moved just above it (mm).
constexpr float kLevelHair = 1e-4f;
// Halvings of an edge to find where the value reaches a level: an edge of
// 5 mm to under 0.001 mm.
constexpr int kBisections = 13;

class EdgeCutter {
public:
    EdgeCutter(SurfacePatch& patch, float level, const PatchValue& valueAt)
        : m_patch(patch), m_level(level), m_valueAt(valueAt)
    {
    }

    // The vertex where level crosses the edge a-b (made once per edge).
    std::uint32_t cut(std::uint32_t a, std::uint32_t b)
    {
        const auto [found, made] = m_cuts.try_emplace(undirectedEdgeKey(a, b), 0u);
        if (!made) {
            return found->second;
        }
        TriMesh& mesh = m_patch.mesh;
        const bool aBelow = m_patch.values[a] < m_level;
        float low = 0.0f, high = 1.0f; // the level lies between, from a toward b
        for (int i = 0; i < kBisections; ++i) {
            const float middle = 0.5f * (low + high);
            const bool below = m_valueAt(glm::mix(mesh.positions[a], mesh.positions[b], middle)) < m_level;
            (below == aBelow ? low : high) = middle;
        }
        const float t = 0.5f * (low + high);
        const auto index = std::uint32_t(mesh.positions.size());
        mesh.positions.push_back(glm::mix(mesh.positions[a], mesh.positions[b], t));
        mesh.normals.push_back(unitOr(glm::mix(mesh.normals[a], mesh.normals[b], t), mesh.normals[a]));
        m_patch.values.push_back(m_level);
        found->second = index;
        return index;
    }

private:
    SurfacePatch& m_patch;
    float m_level;
    const PatchValue& m_valueAt;
    std::unordered_map<std::uint64_t, std::uint32_t> m_cuts;
};

} // namespace

void splitAtLevel(SurfacePatch& patch, float level, const PatchValue& valueAt)
{
    for (float& value : patch.values) {
        if (std::abs(value - level) < kLevelHair) {
            value = level + kLevelHair;
        }
    }
    EdgeCutter cutter(patch, level, valueAt);
    std::vector<glm::uvec3> split;
    split.reserve(patch.mesh.triangles.size());
    for (const glm::uvec3& triangle : patch.mesh.triangles) {
        bool below[3];
        for (int i = 0; i < 3; ++i) {
            below[i] = patch.values[triangle[i]] < level;
        }
        if (below[0] == below[1] && below[1] == below[2]) {
            split.push_back(triangle);
            continue;
        }
        // Turn the corners so that the first is the one alone on its side.
        int lone = 0;
        while (below[lone] == below[(lone + 1) % 3] || below[lone] == below[(lone + 2) % 3]) {
            ++lone;
        }
        const std::uint32_t a = triangle[lone], b = triangle[(lone + 1) % 3], c = triangle[(lone + 2) % 3];
        const std::uint32_t ab = cutter.cut(a, b), ac = cutter.cut(a, c);
        split.push_back({a, ab, ac});
        split.push_back({ab, b, c});
        split.push_back({ab, c, ac});
    }
    patch.mesh.triangles = std::move(split);
}

namespace {

// Keeps the triangles keep(t) says to, and the vertices they use, renumbered.
template <typename Keep> void keepTriangles(SurfacePatch& patch, Keep keep)
{
    TriMesh& mesh = patch.mesh;
    std::erase_if(mesh.triangles, [&](const glm::uvec3& t) { return !keep(t); });
    constexpr std::uint32_t kUnused = ~0u;
    std::vector<std::uint32_t> renumbered(mesh.positions.size(), kUnused);
    SurfacePatch kept;
    for (glm::uvec3& triangle : mesh.triangles) {
        for (int i = 0; i < 3; ++i) {
            std::uint32_t& to = renumbered[triangle[i]];
            if (to == kUnused) {
                to = std::uint32_t(kept.mesh.positions.size());
                kept.mesh.positions.push_back(mesh.positions[triangle[i]]);
                kept.mesh.normals.push_back(mesh.normals[triangle[i]]);
                kept.values.push_back(patch.values[triangle[i]]);
            }
            triangle[i] = to;
        }
    }
    kept.mesh.triangles = std::move(mesh.triangles);
    patch = std::move(kept);
}

} // namespace

void keepBelow(SurfacePatch& patch, float level)
{
    keepTriangles(patch, [&](const glm::uvec3& t) {
        return patch.values[t.x] <= level && patch.values[t.y] <= level && patch.values[t.z] <= level;
    });
}

void keepAbove(SurfacePatch& patch, float level)
{
    keepTriangles(patch, [&](const glm::uvec3& t) {
        return patch.values[t.x] > level || patch.values[t.y] > level || patch.values[t.z] > level;
    });
}

namespace {

bool allPinned(const TriMesh& mesh, const glm::uvec3& t, const PatchPin& pinned)
{
    return pinned(mesh.positions[t.x]) && pinned(mesh.positions[t.y]) && pinned(mesh.positions[t.z]);
}

} // namespace

void keepFacing(SurfacePatch& patch, const glm::vec3& up, float minCosine, const PatchPin& pinned)
{
    keepTriangles(patch, [&](const glm::uvec3& t) {
        const TriMesh& mesh = patch.mesh;
        const glm::vec3 area =
            doubleAreaVector(mesh.positions[t.x], mesh.positions[t.y], mesh.positions[t.z]);
        return glm::dot(area, up) >= minCosine * glm::length(area) || allPinned(mesh, t, pinned);
    });
}

TriMesh pinnedPart(const TriMesh& mesh, const PatchPin& pinned)
{
    TriMesh part;
    part.positions = mesh.positions;
    for (const glm::uvec3& t : mesh.triangles) {
        if (allPinned(mesh, t, pinned)) {
            part.triangles.push_back(t);
        }
    }
    return part;
}

namespace {

// The corners with more than one outline edge leaving them.
std::unordered_set<std::uint32_t> pinchedCorners(const TriMesh& mesh)
{
    std::unordered_map<std::uint32_t, int> leaving;
    std::unordered_set<std::uint32_t> pinched;
    for (const auto& [from, to] : outlineEdges(mesh)) {
        if (++leaving[from] > 1) {
            pinched.insert(from);
        }
    }
    return pinched;
}

// Enough rounds for any real outline; each drops the triangles around its corners.
constexpr int kPinchRounds = 8;

} // namespace

std::size_t openPinches(SurfacePatch& patch)
{
    std::size_t opened = 0;
    for (int round = 0; round < kPinchRounds; ++round) {
        const auto pinched = pinchedCorners(patch.mesh);
        if (pinched.empty()) {
            break;
        }
        opened += pinched.size();
        keepTriangles(patch, [&](const glm::uvec3& t) {
            return pinched.count(t.x) == 0 && pinched.count(t.y) == 0 && pinched.count(t.z) == 0;
        });
        keepLargestPiece(patch);
    }
    return opened;
}

std::size_t keepLargestPiece(SurfacePatch& patch)
{
    const TriMesh& mesh = patch.mesh;
    DisjointSets pieces(mesh.positions.size());
    for (const glm::uvec3& t : mesh.triangles) {
        pieces.unite(t.x, t.y);
        pieces.unite(t.x, t.z);
    }
    std::unordered_map<std::uint32_t, double> area;
    for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
        area[pieces.find(mesh.triangles[t].x)] += glm::length(triangleAreaNormal(mesh, t));
    }
    if (area.size() <= 1) {
        return 0;
    }
    const std::uint32_t largest =
        std::max_element(area.begin(), area.end(), [](const auto& a, const auto& b) {
            return a.second < b.second;
        })->first;
    keepTriangles(patch, [&](const glm::uvec3& t) { return pieces.find(t.x) == largest; });
    return area.size() - 1;
}

} // namespace platefit
