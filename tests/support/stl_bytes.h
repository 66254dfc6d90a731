// Binary STL bytes assembled by hand, independent of the writer under test, to
// feed the readers exactly the files (odd headers, wrong counts) a test needs.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include <glm/glm.hpp>

#include "mesh/tri_mesh.h"

namespace platefit::test {

using Corners = std::array<glm::vec3, 3>;

// An 80-byte header (text padded with spaces), the declared count, then each
// triangle with a zero normal and attribute.
std::string binaryStlBytes(std::string_view header, std::uint32_t declaredCount,
                           const std::vector<Corners>& triangles);

// The corners of every triangle, in file order: what an STL file holds.
std::vector<Corners> cornersOf(const TriMesh& mesh);

} // namespace platefit::test
