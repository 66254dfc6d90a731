// The baseline's conventions (angles, carrying a direction to a new spot, a
// placement snapped to the bone) and the message of a side that ends.
#include "planning/plate/baseline.h"

#include <cmath>

#include "core/number_text.h"
#include "mesh/unit_vector.h"
#include "planning/plate/detail/baseline_trace.h"

namespace platefit {

namespace {

glm::vec3 zeroAngleDirection(const glm::vec3& n)
{
    const glm::vec3 across = glm::cross(n, glm::vec3(0.0f, 0.0f, 1.0f));
    const float length = glm::length(across);
    if (length > 1e-6f) {
        return across / length;
    }
    return glm::vec3(1.0f, 0.0f, 0.0f); // N is parallel to Z, so X is tangent
}

} // namespace

namespace baseline_detail {

std::string endMessage(const std::string& what, float distance, int side, const std::string& why)
{
    std::string message =
        what + " " + fixedText(distance, 1) + " mm from the centre toward " + (side > 0 ? "+D" : "-D");
    return why.empty() ? message : message + " (" + why + ")";
}

} // namespace baseline_detail

const char* methodName(BaselineMethod method) { return method == BaselineMethod::Walk ? "walk" : "cascade"; }

std::optional<BaselineMethod> parseMethod(const std::string& name)
{
    if (name == "walk") {
        return BaselineMethod::Walk;
    }
    if (name == "cascade") {
        return BaselineMethod::Cascade;
    }
    return std::nullopt;
}

glm::vec3 directionFromAngle(const glm::vec3& normal, float degrees)
{
    const glm::vec3 n = unitOr(normal, glm::vec3(0.0f, 0.0f, 1.0f));
    const glm::vec3 d0 = zeroAngleDirection(n);
    const float radians = glm::radians(degrees);
    return glm::normalize(std::cos(radians) * d0 + std::sin(radians) * glm::cross(n, d0));
}

// In [0, 360).
float angleOfDirection(const glm::vec3& normal, const glm::vec3& direction)
{
    const glm::vec3 n = unitOr(normal, glm::vec3(0.0f, 0.0f, 1.0f));
    const glm::vec3 d0 = zeroAngleDirection(n);
    float degrees = glm::degrees(std::atan2(glm::dot(direction, glm::cross(n, d0)), glm::dot(direction, d0)));
    if (degrees < 0.0f) {
        degrees += 360.0f;
    }
    return degrees >= 360.0f ? 0.0f : degrees;
}

glm::vec3 reprojectDirection(const glm::vec3& direction, const glm::vec3& newNormal)
{
    const glm::vec3 n = unitOr(newNormal, glm::vec3(0.0f, 0.0f, 1.0f));
    const glm::vec3 tangent = direction - glm::dot(direction, n) * n;
    // A direction along the new normal has no aim left in the plane: start from 0 deg.
    if (glm::length(tangent) <= 1e-4f * glm::length(direction) || !std::isfinite(glm::length(tangent))) {
        return directionFromAngle(n, 0.0f);
    }
    return glm::normalize(tangent);
}

Expected<Placement> placeOnSurface(const Surface& surface, const glm::vec3& point, const glm::vec3& direction,
                                   float gapReach)
{
    const auto hit = snapToOuterSurface(surface, point, "the centre", gapReach);
    if (!hit) {
        return Error{hit.error()};
    }
    return Placement{hit->point, hit->normal, reprojectDirection(direction, hit->normal)};
}

} // namespace platefit
