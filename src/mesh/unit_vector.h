// Directions: from a vector that may be too short to have one, the part of a
// vector across an axis, and the angle between two (signed about an axis).
#pragma once

#include <cmath>

#include <glm/glm.hpp>

namespace platefit {

// v made unit length, or `fallback` when v is (nearly) zero or not finite.
inline glm::vec3 unitOr(const glm::vec3& v, const glm::vec3& fallback)
{
    const float length = glm::length(v);
    return length > 1e-9f && std::isfinite(length) ? v / length : fallback;
}

// The part of v perpendicular to the unit vector `axis`.
inline glm::vec3 perpendicularTo(const glm::vec3& v, const glm::vec3& axis)
{
    return v - glm::dot(v, axis) * axis;
}

// The angle between a and b (radians, 0 to pi), accurate near 0 and pi alike.
inline float angleBetween(const glm::vec3& a, const glm::vec3& b)
{
    return std::atan2(glm::length(glm::cross(a, b)), glm::dot(a, b));
}

// The angle from `from` to `to` about the unit vector `axis` (radians, -pi to
// pi, counter-clockwise seen from its tip), for vectors across it.
inline float signedAngle(const glm::vec3& from, const glm::vec3& to, const glm::vec3& axis)
{
    return std::atan2(glm::dot(glm::cross(from, to), axis), glm::dot(from, to));
}

} // namespace platefit
