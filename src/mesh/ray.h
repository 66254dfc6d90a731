// A ray: what the camera casts through a pixel and the bone surface answers.
#pragma once

#include <limits>

#include <glm/glm.hpp>

namespace platefit {

struct Ray {
    glm::vec3 origin{0.0f};
    glm::vec3 direction{0.0f, 0.0f, -1.0f}; // need not be unit length
    float tNear = 0.0f;
    float tFar = std::numeric_limits<float>::infinity();
};

} // namespace platefit
