// The direction a template stands along: the normal of its flat base, chosen
// so that its top is a height field over the base plane (every triangle of
// the top faces up, so walls straight down from its outline pass under it).
// Of all directions, the one whose smallest cosine with the top's triangle
// normals is largest: the axis of the smallest cap of the unit sphere that
// holds every normal.
#pragma once

#include <glm/glm.hpp>

#include "mesh/tri_mesh.h"
#include "planning/template/surface_patch.h"

namespace platefit {

struct BaseDirection {
    glm::vec3 up{0.0f, 0.0f, 1.0f}; // unit
    float leastCosine = 1.0f;       // the smallest cosine of a triangle's normal with up
};

// The direction of the smallest cap holding the normals of the mesh's
// triangles (those of no area left out), from their area-weighted mean,
// within a few hundredths of a degree (or the mean, when that is better);
// +Z for a mesh of no area.
BaseDirection heightFieldDirection(const TriMesh& mesh);

// The smallest cosine of a triangle's normal with up (1 for none).
float leastCosine(const TriMesh& mesh, const glm::vec3& up);

// A template's top faces no farther than this from the base's normal: walls
// straight down from its outline then pass under it with room to spare, and
// the printer builds it without supports.
inline constexpr float kTopSteepestDeg = 75.0f;

// The base's direction for the top, the top trimmed where none makes all of
// it a height field: when the direction of heightFieldDirection(top) has
// every triangle within kTopSteepestDeg, that, untrimmed. Otherwise the bone
// under the rings (the triangles whose corners are all `underRings`) sets the direction, the other triangles turned farther than
// kTopSteepestDeg from it are dropped, and the largest piece is kept; the
// direction is then that of what is left (never worse). Returns it, with how
// much of the top's area (mm^2) was dropped and whether the bone under every
// ring is still there (trimming the bone between two plates may leave them
// in two pieces).
struct TrimmedTop {
    BaseDirection direction;
    double areaDropped = 0.0;
    bool ringsKept = true;
};
TrimmedTop standOnBase(SurfacePatch& top, const PatchPin& underRings);

} // namespace platefit
