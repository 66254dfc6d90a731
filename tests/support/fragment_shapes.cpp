#include "support/fragment_shapes.h"

#include <cmath>

#include "support/synthetic_surfaces.h"

namespace platefit::test {

TriMesh symmetricBlobMesh(const RigidMotion& placed, int subdivisions)
{
    TriMesh mesh = sphereMesh(1.0f, subdivisions);
    for (glm::vec3& p : mesh.positions) {
        const glm::vec3 u = glm::normalize(p);
        // Even in u.x (the symmetry), odd in u.y and u.z (no other).
        const float radius =
            40.0f * (1.0f + 0.18f * u.y * u.z + 0.12f * u.z * u.z * u.z + 0.1f * u.y * u.y * u.y -
                     0.15f * u.x * u.x + 0.08f * u.x * u.x * u.y + 0.05f * std::sin(3.0f * u.z));
        p = placed.apply(radius * u);
    }
    computeVertexNormals(mesh);
    return mesh;
}

TriMesh cutFree(const TriMesh& mesh, const glm::vec3& centre, float radius, float gap)
{
    TriMesh cut;
    cut.positions = mesh.positions;
    const auto nearSphere = [&](std::uint32_t v) {
        return std::abs(glm::length(mesh.positions[v] - centre) - radius) < gap / 2.0f;
    };
    for (const glm::uvec3& t : mesh.triangles) {
        const auto inside = [&](std::uint32_t v) { return glm::length(mesh.positions[v] - centre) < radius; };
        const bool straddles = inside(t.y) != inside(t.x) || inside(t.z) != inside(t.x);
        if (!nearSphere(t.x) && !nearSphere(t.y) && !nearSphere(t.z) && !straddles) {
            cut.triangles.push_back(t);
        }
    }
    computeVertexNormals(cut);
    return cut;
}

} // namespace platefit::test
