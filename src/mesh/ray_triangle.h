// Where a ray passes through a triangle: Moller and Trumbore's test, either
// face. The one copy for whoever needs it without a BVH (the benchmark's
// brute-force cascade, the bone's cut along a line).
#pragma once

#include <cmath>
#include <optional>

#include <glm/glm.hpp>

namespace platefit {

// origin + t * direction = a + u (b - a) + v (c - a), with u, v >= 0 and
// u + v <= 1; t of any sign (the caller bounds it). Empty when the ray runs
// along the triangle's plane or passes beside it.
struct RayTriangleHit {
    float t = 0.0f;
    float u = 0.0f;
    float v = 0.0f;
};

inline std::optional<RayTriangleHit> rayThroughTriangle(const glm::vec3& origin, const glm::vec3& direction,
                                                        const glm::vec3& a, const glm::vec3& b, const glm::vec3& c)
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
    return RayTriangleHit{glm::dot(edge2, q) * inverse, u, v};
}

} // namespace platefit
