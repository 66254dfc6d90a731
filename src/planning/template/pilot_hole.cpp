// Pilot holes through a template (see pilot_hole.h).
#include "planning/template/pilot_hole.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <unordered_map>
#include <unordered_set>

#include "planning/template/detail/mesh_edges.h"
#include "planning/template/patch_refinement.h"

namespace platefit {

namespace {

// A rim vertex is found by bisection to well under a thousandth of a mm.
constexpr float kOnWallMm = 0.01f;
// Vertices of the top nearer the rim than this are moved off it, across the
// axis, to this far from it on their side: the rim's corners are then never
// closer than this to another, and no triangle at the rim is a needle that a
// reader of the STL would drop.
constexpr float kRimBandMm = 0.02f;

// p moved across the hole's axis out of the band around its rim.
void moveOffRim(const PilotHole& hole, glm::vec3& p)
{
    const glm::vec3 w = p - hole.point;
    const float along = glm::dot(w, hole.axis);
    const glm::vec3 across = w - along * hole.axis;
    const float radial = glm::length(across);
    const float radius = 0.5f * kPilotHoleDiameterMm;
    if (std::abs(along) <= hole.reachMm && std::abs(radial - radius) < kRimBandMm) {
        const float to = radial < radius ? radius - kRimBandMm : radius + kRimBandMm;
        p += (to / radial - 1.0f) * across;
    }
}

// The outline loops of the top whose every corner is on the hole's wall.
std::vector<std::vector<std::uint32_t>> rimLoops(const TriMesh& top, const PilotHole& hole)
{
    std::unordered_map<std::uint32_t, std::uint32_t> next;
    for (const auto& [from, to] : outlineEdges(top)) {
        if (hole.onWall(top.positions[from]) && hole.onWall(top.positions[to])) {
            next.emplace(from, to);
        }
    }
    std::vector<std::vector<std::uint32_t>> loops;
    std::unordered_set<std::uint32_t> visited;
    for (const auto& [start, ignored] : next) {
        std::vector<std::uint32_t> loop;
        auto at = next.find(start);
        while (at != next.end() && visited.insert(at->first).second) {
            loop.push_back(at->first);
            at = next.find(at->second);
        }
        if (at != next.end() && at->first == start && loop.size() >= 3) {
            loops.push_back(std::move(loop));
        }
    }
    return loops;
}

// Merges every corner of the hole's rims that does not turn on round its
// axis from the last one kept (nor is short of the first, the whole way
// round) into that one; drops the triangles that leaves with no area.
void turnRimsOneWay(SurfacePatch& top, const PilotHole& hole)
{
    std::unordered_map<std::uint32_t, std::uint32_t> mergedInto;
    for (const std::vector<std::uint32_t>& loop : rimLoops(top.mesh, hole)) {
        std::vector<glm::vec3> corners;
        for (std::uint32_t v : loop) {
            corners.push_back(top.mesh.positions[v]);
        }
        const std::vector<float> turned = turnsRound(hole, corners);
        const float round = turned.back();
        const float sense = round < 0.0f ? -1.0f : 1.0f;
        std::size_t kept = 0;
        for (std::size_t i = 1; i < loop.size(); ++i) {
            if (sense * (turned[i] - turned[kept]) > 0.0f && sense * (round - turned[i]) > 0.0f) {
                kept = i;
            } else {
                mergedInto[loop[i]] = loop[kept];
            }
        }
    }
    if (mergedInto.empty()) {
        return;
    }
    for (glm::uvec3& t : top.mesh.triangles) {
        for (int i = 0; i < 3; ++i) {
            if (const auto found = mergedInto.find(t[i]); found != mergedInto.end()) {
                t[i] = found->second;
            }
        }
    }
    std::erase_if(top.mesh.triangles, [](const glm::uvec3& t) { return t.x == t.y || t.y == t.z || t.z == t.x; });
}

} // namespace

std::pair<glm::vec3, glm::vec3> squareTo(const glm::vec3& axis)
{
    const glm::vec3 e1 = glm::normalize(
        glm::cross(axis, std::abs(axis.x) < 0.9f ? glm::vec3(1, 0, 0) : glm::vec3(0, 1, 0)));
    return {e1, glm::cross(axis, e1)};
}

std::vector<float> turnsRound(const PilotHole& hole, std::span<const glm::vec3> loop)
{
    const auto [e1, e2] = squareTo(hole.axis);
    auto angleOf = [&](const glm::vec3& p) {
        const glm::vec3 w = p - hole.point;
        return std::atan2(glm::dot(w, e2), glm::dot(w, e1));
    };
    const float fullTurn = 2.0f * std::numbers::pi_v<float>;
    std::vector<float> turned{0.0f};
    for (std::size_t i = 1; i <= loop.size(); ++i) {
        const float step = std::remainder(angleOf(loop[i % loop.size()]) - angleOf(loop[i - 1]), fullTurn);
        turned.push_back(turned.back() + step);
    }
    return turned;
}

float PilotHole::distance(const glm::vec3& p) const
{
    const glm::vec3 w = p - point;
    const float along = glm::dot(w, axis);
    const float radial = glm::length(w - along * axis);
    const float beyond = std::max(0.0f, std::abs(along) - reachMm);
    return std::sqrt(radial * radial + beyond * beyond);
}

bool PilotHole::onWall(const glm::vec3& p) const
{
    const glm::vec3 w = p - point;
    return std::abs(glm::length(w - glm::dot(w, axis) * axis) - 0.5f * kPilotHoleDiameterMm) <= kOnWallMm;
}

std::string PilotHole::named() const
{
    return "the pilot hole of plate " + std::to_string(plate) + "'s hole " + std::to_string(hole);
}

void cutPilotHoles(SurfacePatch& top, std::span<const PilotHole> holes)
{
    if (holes.empty()) {
        return;
    }
    const PatchValue nearestHole = [&](const glm::vec3& p) {
        float nearest = std::numeric_limits<float>::infinity();
        for (const PilotHole& hole : holes) {
            nearest = std::min(nearest, hole.distance(p));
        }
        return nearest;
    };
    for (std::size_t v = 0; v < top.mesh.positions.size(); ++v) {
        top.values[v] = nearestHole(top.mesh.positions[v]);
    }
    const float radius = 0.5f * kPilotHoleDiameterMm;
    refineNear(top, nearestHole, radius, kPilotHoleEdgeMm);
    for (std::size_t v = 0; v < top.mesh.positions.size(); ++v) {
        for (const PilotHole& hole : holes) {
            moveOffRim(hole, top.mesh.positions[v]);
        }
        top.values[v] = nearestHole(top.mesh.positions[v]);
    }
    splitAtLevel(top, radius, nearestHole);
    keepAbove(top, radius);
    for (const PilotHole& hole : holes) {
        turnRimsOneWay(top, hole);
    }
    keepAbove(top, radius); // the vertices merged away dropped
}

} // namespace platefit
