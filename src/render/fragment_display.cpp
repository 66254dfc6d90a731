// The handle's rings and the mirror plane's square (see fragment_display.h).
#include "render/fragment_display.h"

#include <cmath>

#include <glm/gtc/constants.hpp>

namespace platefit {

namespace {

// Two unit directions across `normal` (unit), at right angles to it and to each other.
std::array<glm::dvec3, 2> acrossOf(const glm::dvec3& normal)
{
    const glm::dvec3 helper = std::abs(normal.x) < 0.9 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0);
    const glm::dvec3 u = glm::normalize(glm::cross(normal, helper));
    return {u, glm::cross(normal, u)};
}

} // namespace

std::vector<glm::vec3> ringPoints(const HandleRing& ring)
{
    const auto [u, v] = acrossOf(glm::normalize(glm::dvec3(ring.axis)));
    std::vector<glm::vec3> points;
    points.reserve(kRingSegments);
    for (int i = 0; i < kRingSegments; ++i) {
        const double angle = 2.0 * glm::pi<double>() * i / kRingSegments;
        points.push_back(glm::vec3(glm::dvec3(ring.centre) +
                                   double(ring.radius) * (std::cos(angle) * u + std::sin(angle) * v)));
    }
    return points;
}

std::array<glm::vec3, 4> mirrorPlaneQuad(const MirrorPlane& plane, const Box& bone)
{
    const glm::dvec3 centre = glm::dvec3(bone.centre());
    const glm::dvec3 foot = centre - glm::dot(centre - plane.point, plane.normal) * plane.normal;
    const double half = 0.5 * double(bone.diagonal());
    const auto [u, v] = acrossOf(plane.normal);
    return {glm::vec3(foot + half * (-u - v)), glm::vec3(foot + half * (u - v)),
            glm::vec3(foot + half * (u + v)), glm::vec3(foot + half * (-u + v))};
}

} // namespace platefit
