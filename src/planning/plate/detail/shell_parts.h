// The parts a plate's shell is stitched from: ring elements posed on the
// bone with quaternions, and bars as rectangular sections joined to the
// rings' port loops, so that the whole is one closed shell.
#pragma once

#include <array>
#include <cstdint>

#include <glm/gtc/quaternion.hpp>

#include "core/expected.h"
#include "mesh/tri_mesh.h"
#include "planning/catalog/catalog.h"
#include "planning/plate/chain_on_bone.h"

namespace platefit {

// A bridge's cross-section as four shell vertices: bottom -L, bottom +L, top +L,
// top -L, with L = t x n. Joining two in this order faces the tube outward.
using Section = std::array<std::uint32_t, 4>;

// Sorts a placed port's four vertices into the Section order of the bridge
// running along frame.t.
Expected<Section> portSection(const TriMesh& shell, const RingPort& port, std::uint32_t base,
                              const BarFrame& frame, float thickness);

Section addSection(TriMesh& shell, const BarFrame& frame, float halfWidth, float thickness);

void joinSections(TriMesh& shell, const Section& a, const Section& b);

// A ring where it stands on the bone: its underside's centre, its normal and
// where its local +Z points (perpendicular to the normal).
struct RingPose {
    glm::vec3 centre{0.0f};
    glm::vec3 normal{0.0f, 0.0f, 1.0f};
    glm::vec3 forward{0.0f, 0.0f, 1.0f};
};

// Local +Y onto the normal, then local +Z turned about it onto forward.
glm::quat ringRotation(const RingPose& pose);

} // namespace platefit
