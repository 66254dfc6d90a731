// Splitting a polygon into triangles by ear clipping, which also handles
// concave ones: an OBJ face, the flat base of a bending template (with holes
// where pilot holes pass through it).
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include <glm/glm.hpp>

namespace platefit {

// Appends the triangles of the polygon `corners` (indices into positions),
// keeping its winding. Returns false when part of it had to be split as a fan
// instead: it crosses itself (no ear is left), or the work passed
// limits::kEarClippingBudget; a fan is exact only for a convex polygon. A
// corner may appear twice (the two sides of a cut to a hole).
bool triangulatePolygon(const std::vector<glm::vec3>& positions, std::span<const std::uint32_t> corners,
                        std::vector<glm::uvec3>& out);

// What triangulatePolygonWithHoles did.
struct PolygonWithHolesSplit {
    bool earsOnly = false;                  // as triangulatePolygon's answer
    std::optional<std::size_t> holeOutside; // a hole not inside the outline: nothing was appended
};

// The same for a flat polygon with holes inside it, each running the other
// way round: every hole is joined to the outline by a cut from its corner
// farthest along one direction of the plane to a corner it sees there (each
// side of the cut becomes an edge of a triangle), and the one polygon that
// makes is ear clipped.
PolygonWithHolesSplit triangulatePolygonWithHoles(const std::vector<glm::vec3>& positions,
                                                  std::span<const std::uint32_t> outline,
                                                  const std::vector<std::vector<std::uint32_t>>& holes,
                                                  std::vector<glm::uvec3>& out);

} // namespace platefit
