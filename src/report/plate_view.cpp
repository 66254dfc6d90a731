// The plate picture's camera (see plate_view.h).
#include "report/detail/plate_view.h"

#include <algorithm>
#include <cmath>

#include <glm/gtc/quaternion.hpp>

namespace platefit {

namespace {

// Below this the normal is too near superior or inferior for "superior up".
constexpr float minUpLength = 0.3f;

// A share of the plate's size added on every side, so the bone the plate is
// judged against is in the picture too.
constexpr float boneAroundShare = 0.2f;

} // namespace

Camera plateCamera(const PlateViewInput& input)
{
    const glm::vec3 back = glm::normalize(input.normal);
    glm::vec3 up = glm::vec3(0, 0, 1) - back.z * back;
    if (glm::length(up) < minUpLength) {
        up = glm::vec3(0, -1, 0) - glm::dot(glm::vec3(0, -1, 0), back) * back;
    }
    up = glm::normalize(up);
    const glm::vec3 right = glm::cross(up, back);
    Camera camera;
    camera.setOrientation(glm::quat_cast(glm::mat3(right, up, back)));
    camera.frame(input.bone, input.aspect);
    Box around = input.plate;
    const glm::vec3 margin(std::max(boneAroundShare * around.diagonal(), 1.0f));
    around.min -= margin;
    around.max += margin;
    camera.focus(around, input.aspect);
    return camera;
}

} // namespace platefit
