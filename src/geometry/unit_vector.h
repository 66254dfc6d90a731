// A direction from a vector that may be too short to have one.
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

} // namespace platefit
