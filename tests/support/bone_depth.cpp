// Depth inside the bone by ray parity and closest point; a slab cut out of a mesh.
#include "support/bone_depth.h"

#include <algorithm>

namespace platefit::test {

float depthInside(const Surface& surface, const glm::vec3& point, const glm::vec3& direction)
{
    int crossings = 0;
    float from = 0.0f;
    for (int k = 0; k < 256; ++k) {
        const auto hit = surface.pick({point, direction, from});
        if (!hit) {
            break;
        }
        ++crossings;
        from = hit->distance + 1e-4f;
    }
    if (crossings % 2 == 0) {
        return 0.0f;
    }
    const auto nearest = surface.closestPoint(point);
    return nearest ? nearest->distance : 0.0f;
}

float deepestInside(const Surface& surface, const TriMesh& mesh)
{
    float deepest = 0.0f;
    for (const glm::vec3& p : mesh.positions) {
        deepest = std::max(deepest, depthInside(surface, p));
    }
    return deepest;
}

CutMesh withoutSlab(const TriMesh& mesh, const glm::vec3& point, const glm::vec3& normal, float width,
                    float reach)
{
    CutMesh result;
    TriMesh& cut = result.mesh;
    cut.positions = mesh.positions;
    for (const glm::uvec3& t : mesh.triangles) {
        const float a = glm::dot(mesh.positions[t.x] - point, normal),
                    b = glm::dot(mesh.positions[t.y] - point, normal),
                    c = glm::dot(mesh.positions[t.z] - point, normal);
        const bool near = glm::distance(mesh.positions[t.x], point) <= reach ||
                          glm::distance(mesh.positions[t.y], point) <= reach ||
                          glm::distance(mesh.positions[t.z], point) <= reach;
        // Kept only when wholly on one side of the slab: the gap is nowhere narrower than its width.
        if (!near || std::min({a, b, c}) >= 0.5f * width || std::max({a, b, c}) <= -0.5f * width) {
            cut.triangles.push_back(t);
        } else {
            result.halfGap = std::max({result.halfGap, std::abs(a), std::abs(b), std::abs(c)});
        }
    }
    computeVertexNormals(cut);
    return result;
}

} // namespace platefit::test
