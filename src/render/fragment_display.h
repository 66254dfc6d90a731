// What the scene draws of the bone's fragments, as geometry (no GL): the
// selected fragment's handle (a ring about each axis through its pivot) and
// the mirror plane as a square over the bone. The viewer hit-tests the rings
// on the same points the scene draws.
#pragma once

#include <array>
#include <vector>

#include <glm/glm.hpp>

#include "mesh/tri_mesh.h"
#include "planning/fragments/mirror_plane.h"

namespace platefit {

// A circle of `radius` mm about `centre` in the plane normal to `axis` (unit).
struct HandleRing {
    glm::vec3 centre{0.0f};
    glm::vec3 axis{0.0f, 0.0f, 1.0f};
    float radius = 1.0f;
    bool operator==(const HandleRing&) const = default;
};

inline constexpr int kRingSegments = 72;

// The ring as a closed polyline of kRingSegments points (the first not repeated).
std::vector<glm::vec3> ringPoints(const HandleRing& ring);

// The square of the plane that covers the bone: centred on the foot of the
// box's centre on the plane, as wide as the box's diagonal, corners in order
// around it.
std::array<glm::vec3, 4> mirrorPlaneQuad(const MirrorPlane& plane, const Box& bone);

} // namespace platefit
