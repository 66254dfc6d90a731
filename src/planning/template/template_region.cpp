// A template's region on the bone (see template_region.h).
#include "planning/template/template_region.h"

#include <algorithm>
#include <limits>
#include <unordered_map>
#include <utility>

#include "mesh/disjoint_sets.h"
#include "planning/template/detail/mesh_edges.h"

namespace platefit {

namespace {

// The candidates (indices into `triangles`) reached from the seeds through shared edges.
std::vector<bool> reachedFrom(const TriMesh& mesh, const std::vector<std::uint32_t>& triangles,
                              const std::vector<std::size_t>& seeds)
{
    std::vector<std::pair<std::uint64_t, std::size_t>> edges;
    edges.reserve(3 * triangles.size());
    for (std::size_t i = 0; i < triangles.size(); ++i) {
        const glm::uvec3& t = mesh.triangles[triangles[i]];
        edges.push_back({undirectedEdgeKey(t.x, t.y), i});
        edges.push_back({undirectedEdgeKey(t.y, t.z), i});
        edges.push_back({undirectedEdgeKey(t.z, t.x), i});
    }
    std::sort(edges.begin(), edges.end());
    std::vector<std::vector<std::size_t>> neighbours(triangles.size());
    for (std::size_t e = 0; e + 1 < edges.size(); ++e) {
        for (std::size_t f = e + 1; f < edges.size() && edges[f].first == edges[e].first; ++f) {
            neighbours[edges[e].second].push_back(edges[f].second);
            neighbours[edges[f].second].push_back(edges[e].second);
        }
    }
    std::vector<bool> reached(triangles.size(), false);
    std::vector<std::size_t> stack;
    for (std::size_t seed : seeds) {
        if (!reached[seed]) {
            reached[seed] = true;
            stack.push_back(seed);
        }
    }
    while (!stack.empty()) {
        const std::size_t at = stack.back();
        stack.pop_back();
        for (std::size_t next : neighbours[at]) {
            if (!reached[next]) {
                reached[next] = true;
                stack.push_back(next);
            }
        }
    }
    return reached;
}

} // namespace

std::vector<std::uint32_t> plateRegion(const Surface& bone, const PlateFootprint& footprint, float margin)
{
    const TriMesh& mesh = bone.mesh();
    std::vector<std::uint32_t> near;
    bone.trianglesNear(footprint.middle, footprint.reach + margin, near);
    std::sort(near.begin(), near.end());
    std::unordered_map<std::uint32_t, float> distance;
    auto distanceOf = [&](std::uint32_t v) {
        const auto [found, made] = distance.try_emplace(v, 0.0f);
        if (made) {
            found->second = footprint.distance(mesh.positions[v]);
        }
        return found->second;
    };
    std::vector<std::uint32_t> candidates;
    for (std::uint32_t t : near) {
        const glm::uvec3& corners = mesh.triangles[t];
        if (std::min({distanceOf(corners.x), distanceOf(corners.y), distanceOf(corners.z)}) <= margin) {
            candidates.push_back(t);
        }
    }
    std::vector<std::size_t> seeds;
    for (const FootprintDisc& disc : footprint.discs) {
        if (const auto hit = bone.closestPoint(disc.centre, margin)) {
            const auto at = std::lower_bound(candidates.begin(), candidates.end(), hit->triangle);
            if (at != candidates.end() && *at == hit->triangle) {
                seeds.push_back(std::size_t(at - candidates.begin()));
            }
        }
    }
    const std::vector<bool> reached = reachedFrom(mesh, candidates, seeds);
    std::vector<std::uint32_t> region;
    for (std::size_t i = 0; i < candidates.size(); ++i) {
        if (reached[i]) {
            region.push_back(candidates[i]);
        }
    }
    return region;
}

std::vector<std::vector<std::size_t>>
groupTouchingRegions(const TriMesh& bone, const std::vector<std::vector<std::uint32_t>>& regions)
{
    DisjointSets groups(regions.size());
    std::unordered_map<std::uint32_t, std::uint32_t> claimedBy; // bone vertex -> first region using it
    for (std::uint32_t r = 0; r < regions.size(); ++r) {
        for (std::uint32_t t : regions[r]) {
            for (int i = 0; i < 3; ++i) {
                const auto [found, made] = claimedBy.try_emplace(bone.triangles[t][i], r);
                if (!made && found->second != r) {
                    groups.unite(found->second, r);
                }
            }
        }
    }
    std::vector<std::vector<std::size_t>> grouped;
    std::unordered_map<std::uint32_t, std::size_t> groupOf; // root -> index in grouped
    for (std::uint32_t r = 0; r < regions.size(); ++r) {
        const auto [found, made] = groupOf.try_emplace(groups.find(r), grouped.size());
        if (made) {
            grouped.emplace_back();
        }
        grouped[found->second].push_back(r);
    }
    return grouped;
}

float footprintsDistance(const std::vector<const PlateFootprint*>& footprints, const glm::vec3& p)
{
    float nearest = std::numeric_limits<float>::infinity();
    for (const PlateFootprint* footprint : footprints) {
        nearest = std::min(nearest, footprint->distance(p));
    }
    return nearest;
}

SurfacePatch regionPatch(const TriMesh& bone, const std::vector<const std::vector<std::uint32_t>*>& regions,
                         const std::vector<const PlateFootprint*>& footprints)
{
    std::vector<std::uint32_t> triangles;
    for (const auto* region : regions) {
        triangles.insert(triangles.end(), region->begin(), region->end());
    }
    std::sort(triangles.begin(), triangles.end());
    triangles.erase(std::unique(triangles.begin(), triangles.end()), triangles.end());
    SurfacePatch patch;
    std::unordered_map<std::uint32_t, std::uint32_t> local; // bone vertex -> patch vertex
    for (std::uint32_t t : triangles) {
        glm::uvec3 corners;
        for (int i = 0; i < 3; ++i) {
            const std::uint32_t v = bone.triangles[t][i];
            const auto [found, made] = local.try_emplace(v, std::uint32_t(patch.mesh.positions.size()));
            if (made) {
                patch.mesh.positions.push_back(bone.positions[v]);
                patch.mesh.normals.push_back(bone.normals[v]);
                patch.values.push_back(footprintsDistance(footprints, bone.positions[v]));
            }
            corners[i] = found->second;
        }
        patch.mesh.triangles.push_back(corners);
    }
    return patch;
}

} // namespace platefit
