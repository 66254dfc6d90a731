// The bundled sample CT (build/sample/skull_2.9.inr, the viewer's default
// bone) with a fracture gap cut through its chin: its surface at iso 2.9, the
// triangles within 1 mm of the mid-sagittal plane x = 120 and 30 mm of the
// chin removed (withoutSlab), so the bone behind the chin (the skull's base,
// 100 mm back) shows through the gap; and where the uncut chin's front is, to
// measure the points of the gap against.
#pragma once

#include <array>
#include <memory>
#include <optional>

#include "planning/bone/surface.h"

namespace platefit::test {

struct ChinGap {
    std::shared_ptr<const Surface> whole; // the uncut surface
    TriMesh cut;                          // with the gap
    float halfGap = 0.0f;                 // how far from x = 120 the removed triangles reached
    // The gap on the chin's front (the uncut surface's points at x = 120):
    // from below the lower incisors' roots (z = 42) down to the chin's lower edge (z = 18).
    std::array<glm::vec3, 3> line{};
};

// Empty, with a message, when the sample is missing (Debian package libcgal-demo).
std::optional<ChinGap> sampleChinGap();

// The uncut chin's front at (x, z): where a ray along +y (from the face) first meets it.
glm::vec3 chinFront(const Surface& whole, float x, float z);

} // namespace platefit::test
