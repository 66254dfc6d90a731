// Walking the plate's chain in 3D: a bar is walked from its ring's frame by
// the bends its chain gave it in the section plane, with an even turn in the
// plate's own plane (the bone path's sideways turn) and an even twist about
// its heading (the bone's turn across the plate), so consecutive rings stand
// exactly as their bar puts them: a pitch apart, bent no more than it is.
#pragma once

#include <vector>

#include <glm/glm.hpp>

#include "planning/plate/detail/plate_chain.h"

namespace platefit {

// Where the plate is at a place along it: the point, its heading and its
// normal (away from the bone, perpendicular to the heading).
struct PlateFrame {
    glm::vec3 p{0.0f};
    glm::vec3 d{1.0f, 0.0f, 0.0f};
    glm::vec3 n{0.0f, 0.0f, 1.0f};
};

// The frames along `bar` (its turns counter-clockwise in the section plane as
// it is walked) walked from `start`: `bendSign` * (d x n) is the axis a
// positive turn is about (+1 walked toward +sigma, -1 toward -sigma); `inplane`
// and `twist` are turned evenly about n and d over its length. The first frame
// is `start`, the last the bar's end, one every quarter mm or less between.
std::vector<PlateFrame> walkBar(const PlateFrame& start, const ChainBar& bar, float bendSign, float inplane,
                                float twist);

// The most even in-plane turn `bar` can take as well as its bends, the
// curvature of each of its arcs kept within 1 / radius.
float inplaneRoom(const ChainBar& bar, float radius);

} // namespace platefit
