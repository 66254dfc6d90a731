// How the bone lies under a plate across its width: a plate laid along a
// trough or beside a ridge rests on the bone's highest points under its
// footprint, not on the path, and tilts across to lie on them. The bone is
// looked for only a few mm up, so a wall beside the path can never lift the
// plate off the bone it lies on.
#pragma once

#include <vector>

#include "planning/bone/surface.h"
#include "planning/plate/detail/section_plane.h"

namespace platefit {

// Bone higher than this beside a path counts as this high: a wall, not a
// patch of bone a plate's edge rests on.
inline constexpr float kHighestRise = 3.0f; // mm

// Where a flat plate across the path rests, at a point of it.
struct RestAcross {
    float rise = 0.0f; // its underside's height over the path point, along the section normal, mm
    float tilt = 0.0f; // its turn about the path's tangent from the section normal (radians, right-handed)
};

// For each point of the developed path: how a flat plate `halfWidth` wide to
// either side, pressed down along the section normal, comes to rest on the
// bone across the path (on the path itself when the bone falls away beside it).
std::vector<RestAcross> restAcross(const Surface& surface, const DevelopedCurve& path, float halfWidth);

} // namespace platefit
