// A ring resting on the bone: rigid and flat, it keeps the centreline's normal
// (the bone's, across the plate) and is moved along it until its underside
// touches the bone's highest point under its footprint. Over a groove or a
// concave patch it sits on the high points; over a span it finds no bone.
#pragma once

#include <vector>

#include <glm/gtc/quaternion.hpp>

#include "planning/baseline.h"
#include "planning/catalog.h"
#include "planning/surface.h"

namespace platefit {

struct RingPose {
    glm::vec3 center{0.0f}; // centre of the underside (the bottom of the hole)
    glm::vec3 normal{0.0f, 0.0f, 1.0f};
    glm::vec3 forward{0.0f, 0.0f, 1.0f};        // where the ring's local +Z points, perpendicular to normal
    glm::quat rotation{1.0f, 0.0f, 0.0f, 0.0f}; // local +Y onto normal, local +Z onto forward
    float lift = 0.0f;      // how far resting moved it along its normal from where it started, mm
    bool boneUnder = false; // some bone under its footprint
};

// The pose of a ring at `at` (a centreline point) whose local +Z turns to forward.
RingPose ringPose(const CentrelinePoint& at, const glm::vec3& forward);

// The points of the ring's footprint, in its local frame (y = 0): the outline
// and hole rim of the element's bottom face, a circle between them and the
// hole's inside (its centre and a circle).
std::vector<glm::vec3> footprintPoints(const RingElement& element, const PlateSpec& plate);

// Moves the pose along its normal onto the highest bone under the footprint
// (unchanged when there is no bone under it).
RingPose restOnBone(const Surface& surface, const PlateSpec& plate, const std::vector<glm::vec3>& footprint,
                    RingPose pose);

// How far the bone rises above the plane through `point` with unit normal
// `up`, looked for from `above` mm over the plane down to `below` mm under it
// (from twice, four times... as high, to 24 mm, while the look starts inside
// the bone: a wall beside the path); empty when there is no bone there.
std::optional<float> boneRise(const Surface& surface, const glm::vec3& point, const glm::vec3& up,
                              float above, float below);

} // namespace platefit
