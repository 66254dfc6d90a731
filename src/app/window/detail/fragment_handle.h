// The fragment handle's geometry, without a window: its rings about the
// fragment's centre, which ring is under the mouse, and the motion a drag
// makes: on the view plane (the point grabbed follows the mouse) or along a
// ring (a turn about its axis through the centre).
#pragma once

#include <vector>

#include <glm/glm.hpp>

#include "planning/fragments/rigid_motion.h"
#include "render/camera.h"
#include "render/fragment_display.h"

namespace platefit {

// Rings about the x, y and z axes through `centre`, a little wider than the
// fragment (`reach`: its farthest point from the centre, mm), so they can be
// grabbed beside it, and the same size however it is turned.
std::vector<HandleRing> handleRings(const glm::vec3& centre, float reach);

// The ring whose drawn line passes within `reach` pixels of `pixel` (the
// nearest), -1 when none does.
int ringUnder(const std::vector<HandleRing>& rings, const Camera& camera, glm::ivec2 viewSize,
              glm::vec2 pixel, float reach);

// The shift on the plane through `pivot` facing the camera that takes the point
// of it under `from` to the point under `to`.
glm::dvec3 viewPlaneShift(const Camera& camera, glm::ivec2 viewSize, const glm::vec3& pivot, glm::vec2 from,
                          glm::vec2 to);

// The turn about the ring's axis through its centre that takes the point of
// the ring's plane under `from` to the direction of the point under `to`; none
// when either pixel's ray runs (nearly) along that plane: a ring seen edge-on
// is not turned.
RigidMotion ringTurn(const Camera& camera, glm::ivec2 viewSize, const HandleRing& ring, glm::vec2 from,
                     glm::vec2 to);

} // namespace platefit
