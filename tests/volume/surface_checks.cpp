// Sphere distance and normal checks for the isosurface tests.
#include "surface_checks.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace platefit::test {

float worstSphereDistance(const TriMesh& mesh, glm::vec3 centre, const std::vector<float>& radii)
{
    float worst = 0.0f;
    for (const glm::vec3& p : mesh.positions) {
        float best = 1e30f;
        for (float r : radii) {
            best = std::min(best, std::fabs(glm::distance(p, centre) - r));
        }
        worst = std::max(worst, best);
    }
    return worst;
}

float radialNormalFraction(const TriMesh& mesh, glm::vec3 centre, float sign)
{
    std::size_t good = 0;
    for (std::size_t v = 0; v < mesh.positions.size(); ++v) {
        const glm::vec3 radial = glm::normalize(mesh.positions[v] - centre) * sign;
        good +=
            glm::dot(radial, mesh.normals[v]) > std::cos(25.0f * std::numbers::pi_v<float> / 180.0f) ? 1 : 0;
    }
    return mesh.positions.empty() ? 0.0f : float(good) / float(mesh.positions.size());
}

double ballVolume(float radius) { return 4.0 / 3.0 * std::numbers::pi * double(radius) * radius * radius; }

} // namespace platefit::test
