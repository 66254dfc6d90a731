// Brute-force cascade baseline (see brute_force_baseline.h).
#include "cli/bench/detail/brute_force_baseline.h"

#include <cmath>
#include <limits>
#include <optional>

#include "mesh/ray_triangle.h"

namespace platefit {

BruteForceBaseline bruteForceCascade(const TriMesh& mesh, const Placement& placement, float halfLength,
                                     float accuracy)
{
    BruteForceBaseline result;
    const float radius = 2.0f * halfLength;
    std::vector<std::size_t> region;
    for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
        const glm::uvec3& tri = mesh.triangles[t];
        for (int corner = 0; corner < 3; ++corner) {
            const glm::vec3 offset = mesh.positions[tri[corner]] - placement.centre;
            if (glm::dot(offset, offset) <= radius * radius) {
                region.push_back(t);
                break;
            }
        }
    }
    result.regionTriangles = region.size();

    const float lift = halfLength;
    const glm::vec3 down = -placement.normal;
    const int steps = static_cast<int>(std::floor(halfLength / accuracy + 1e-4f));
    std::size_t zero = 0; // the sample of the centre ray (or the first hit)
    for (int k = -steps; k <= steps; ++k) {
        const glm::vec3 origin = placement.centre + (static_cast<float>(k) * accuracy) * placement.direction +
                                 lift * placement.normal;
        float nearest = std::numeric_limits<float>::infinity();
        BaselineSample sample;
        for (std::size_t t : region) {
            const glm::uvec3& tri = mesh.triangles[t];
            const auto hit = rayThroughTriangle(origin, down, mesh.positions[tri.x], mesh.positions[tri.y],
                                                mesh.positions[tri.z]);
            if (hit && hit->t >= 0.0f && hit->t < nearest) {
                nearest = hit->t;
                sample.p = origin + hit->t * down;
                const float w = 1.0f - hit->u - hit->v;
                const glm::vec3 n = mesh.normals.empty()
                                        ? glm::cross(mesh.positions[tri.y] - mesh.positions[tri.x],
                                                     mesh.positions[tri.z] - mesh.positions[tri.x])
                                        : w * mesh.normals[tri.x] + hit->u * mesh.normals[tri.y] +
                                              hit->v * mesh.normals[tri.z];
                sample.n = glm::normalize(n);
            }
        }
        if (std::isfinite(nearest)) {
            if (k == 0) {
                zero = result.samples.size();
            }
            result.samples.push_back(sample);
        }
    }
    // Arc length along the chain of hits, zero at the centre.
    std::vector<BaselineSample>& samples = result.samples;
    for (std::size_t i = zero + 1; i < samples.size(); ++i) {
        samples[i].s = samples[i - 1].s + glm::length(samples[i].p - samples[i - 1].p);
    }
    for (std::size_t i = zero; i-- > 0;) {
        samples[i].s = samples[i + 1].s - glm::length(samples[i + 1].p - samples[i].p);
    }
    return result;
}

} // namespace platefit
