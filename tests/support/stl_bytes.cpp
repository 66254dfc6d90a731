// Hand-made binary STL bytes for reader tests.
#include "support/stl_bytes.h"

#include <cstring>

namespace platefit::test {

std::string binaryStlBytes(std::string_view header, std::uint32_t declaredCount,
                           const std::vector<Corners>& triangles)
{
    std::string bytes(80, ' ');
    bytes.replace(0, header.size(), header);
    auto append = [&bytes](const void* data, std::size_t size) {
        bytes.append(static_cast<const char*>(data), size);
    };
    append(&declaredCount, 4);
    const float zero[3] = {0.0f, 0.0f, 0.0f};
    for (const Corners& triangle : triangles) {
        append(zero, 12);
        for (const glm::vec3& p : triangle) {
            const float xyz[3] = {p.x, p.y, p.z};
            append(xyz, 12);
        }
        bytes.append(2, '\0');
    }
    return bytes;
}

std::vector<Corners> cornersOf(const TriMesh& mesh)
{
    std::vector<Corners> corners;
    for (const glm::uvec3& t : mesh.triangles) {
        corners.push_back({mesh.positions[t.x], mesh.positions[t.y], mesh.positions[t.z]});
    }
    return corners;
}

} // namespace platefit::test
