// A bridge as a bent bar: its underside's middle line runs along the plate's
// centreline, blended near each ring into the ring's port so that it leaves and
// enters the rings along their direction (C1), and is raised where the bone
// would rise into it (smoothly, by a bump that keeps the ends; right at a port
// only as much as needed). Over a groove or a gap it passes across.
#pragma once

#include <vector>

#include "planning/baseline.h"
#include "planning/catalog.h"
#include "planning/surface.h"

namespace platefit {

// A frame of the bar's underside: the middle of its bottom face, the normal
// away from the bone and the tangent toward +s.
struct BarFrame {
    glm::vec3 p{0.0f};
    glm::vec3 n{0.0f, 0.0f, 1.0f};
    glm::vec3 t{1.0f, 0.0f, 0.0f};
    float sigma = 0.0f; // where it is along the plate's centreline

    glm::vec3 lateral() const { return glm::cross(t, n); }
};

// A ring's port as a bar's end: its bottom middle, its ring's normal and
// direction, and where along the centreline the port is.
using BarEnd = BarFrame;

struct Bar {
    std::vector<BarFrame> frames; // strictly between the two ports
    float raised = 0.0f;          // the most it was raised to clear the bone, mm
};

// The bar from one port to the next. Without a surface it is not raised.
Bar bendBar(const Surface* surface, const PlateSpec& plate, const std::vector<CentrelinePoint>& centreline,
            const BarEnd& from, const BarEnd& to);

} // namespace platefit
