// Pilot holes through a template (see pilot_hole.h).
#include "planning/template/pilot_hole.h"

#include <algorithm>
#include <cmath>
#include <limits>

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
    if (std::abs(along) <= kPilotHoleReachMm && std::abs(radial - radius) < kRimBandMm) {
        const float to = radial < radius ? radius - kRimBandMm : radius + kRimBandMm;
        p += (to / radial - 1.0f) * across;
    }
}

} // namespace

float PilotHole::distance(const glm::vec3& p) const
{
    const glm::vec3 w = p - point;
    const float along = glm::dot(w, axis);
    const float radial = glm::length(w - along * axis);
    const float beyond = std::max(0.0f, std::abs(along) - kPilotHoleReachMm);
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
}

} // namespace platefit
