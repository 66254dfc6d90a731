// Pilot holes (`platefit template --holes`): a hole 1.5 mm across along each
// screw's axis, straight through the template from its top to its base (or
// blind, where the axis cannot reach the base: pilot_hole_wall.h), to mark
// the drill points. The top is cut along the hole's rim (made finer
// there first, so the rim is round on coarse bone), and closeIntoSolid gives
// each rim the hole's wall.
#pragma once

#include <cstddef>
#include <limits>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include <glm/glm.hpp>

#include "planning/template/surface_patch.h"

namespace platefit {

inline constexpr float kPilotHoleDiameterMm = 1.5f;
// No edge of the top near a hole's rim is longer than this: the rim is a
// polygon of about 20 corners or more, within 0.01 mm of the round hole.
inline constexpr float kPilotHoleEdgeMm = 0.25f;
// The top is cut where it is within this of the hole's point along its axis
// (a ring that fits stands at most 1.5 mm off the bone), or of where the axis
// meets the bone, when farther (a ring over bone that falls away under it),
// so that bone the axis meets farther on is not.
inline constexpr float kPilotHoleReachMm = 5.0f;
// A hole turned farther than this from the base's normal is blind
// (pilot_hole_wall.h): through, its wall would run along the base rather
// than through it.
inline constexpr float kPilotHoleSteepestDeg = 60.0f;

struct PilotHole {
    glm::vec3 point{0.0f};             // on its axis: the centre of its ring's underside
    glm::vec3 axis{0.0f, 0.0f, -1.0f}; // unit, the screw's axis, into the bone
    std::size_t plate = 0;             // the plate's number in the plan (from 1)
    std::size_t hole = 0;              // the plate's hole (from 1)
    // Below infinity once a deeper wall of the hole ran into another part of
    // the template: it is then blind, at most this deep (pilot_hole_wall.h).
    float deepestMm = std::numeric_limits<float>::infinity();
    float reachMm = kPilotHoleReachMm; // the top is cut within this of point along the axis

    // Distance from the axis, for points within reachMm of point
    // along it; beyond, what lies past that reach is added.
    float distance(const glm::vec3& p) const;
    // Whether p lies on the hole's rim or wall (within a hundredth of a mm).
    bool onWall(const glm::vec3& p) const;
    // "the pilot hole of plate 1's hole 2", for messages.
    std::string named() const;
};

// Two unit directions square to the unit vector and to each other.
std::pair<glm::vec3, glm::vec3> squareTo(const glm::vec3& axis);

// How far each corner of a loop round the hole's axis has turned about it
// from the first (radians, step by step, each step the shorter way), and
// last the whole way back to the first: one more value than corners.
std::vector<float> turnsRound(const PilotHole& hole, std::span<const glm::vec3> loop);

// Cuts the holes out of the top: its values become the distance to the
// nearest hole; the top is made finer near them, split along their rims and
// the triangles inside dropped. Each rim then turns one way round its axis:
// a corner of it that does not turn on from the last one kept (where the
// bone, seen along the axis, folds by a few thousandths of a mm) is merged
// into that one, so that a wall down the axis does not fold over itself.
void cutPilotHoles(SurfacePatch& top, std::span<const PilotHole> holes);

} // namespace platefit
