// Brute-force cascade baseline (see brute_force_baseline.h).
#include "cli/bench/detail/brute_force_baseline.h"

#include <cmath>
#include <limits>
#include <optional>

namespace platefit {

namespace {

struct TriangleHit {
    float t = 0.0f;
    float u = 0.0f;
    float v = 0.0f;
};

// Möller–Trumbore, both faces.
std::optional<TriangleHit> intersect(const glm::vec3& origin, const glm::vec3& direction, const glm::vec3& a,
                                     const glm::vec3& b, const glm::vec3& c)
{
    const glm::vec3 edge1 = b - a;
    const glm::vec3 edge2 = c - a;
    const glm::vec3 p = glm::cross(direction, edge2);
    const float determinant = glm::dot(edge1, p);
    if (std::abs(determinant) < 1e-12f) {
        return std::nullopt;
    }
    const float inverse = 1.0f / determinant;
    const glm::vec3 toOrigin = origin - a;
    const float u = glm::dot(toOrigin, p) * inverse;
    if (u < 0.0f || u > 1.0f) {
        return std::nullopt;
    }
    const glm::vec3 q = glm::cross(toOrigin, edge1);
    const float v = glm::dot(direction, q) * inverse;
    if (v < 0.0f || u + v > 1.0f) {
        return std::nullopt;
    }
    return TriangleHit{glm::dot(edge2, q) * inverse, u, v};
}

} // namespace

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
            const auto hit =
                intersect(origin, down, mesh.positions[tri.x], mesh.positions[tri.y], mesh.positions[tri.z]);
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
