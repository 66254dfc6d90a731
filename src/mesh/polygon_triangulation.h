// Splitting a polygon into triangles by ear clipping, which also handles
// concave ones: an OBJ face, the flat base of a bending template.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include <glm/glm.hpp>

namespace platefit {

// Appends the triangles of the polygon `corners` (indices into positions),
// keeping its winding. Returns false when part of it had to be split as a fan
// instead: it crosses itself (no ear is left), or the work passed
// limits::kEarClippingBudget; a fan is exact only for a convex polygon.
bool triangulatePolygon(const std::vector<glm::vec3>& positions, std::span<const std::uint32_t> corners,
                        std::vector<glm::uvec3>& out);

} // namespace platefit
