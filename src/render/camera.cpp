// The orbit camera's math: a quaternion turned by a virtual trackball (no fixed
// up axis, so nothing flips at the poles), perspective projection, and the
// pixel <-> world mappings the UI picks with.
#include "render/camera.h"

#include <algorithm>
#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

namespace platefit {
namespace {

// The nearest the near clip plane comes to the eye, in scene radii.
constexpr float nearestClip = 0.005f;

// Normalized device coordinates of a pixel position (y up).
glm::vec2 toNdc(glm::vec2 pixel, glm::ivec2 viewport)
{
    const glm::vec2 size = glm::max(glm::vec2(viewport), glm::vec2(1.0f));
    return {2.0f * pixel.x / size.x - 1.0f, 1.0f - 2.0f * pixel.y / size.y};
}

float aspectOf(glm::ivec2 viewport)
{
    return static_cast<float>(std::max(viewport.x, 1)) / static_cast<float>(std::max(viewport.y, 1));
}

// Shoemake's sphere inside, Holroyd's hyperbolic sheet outside: the mapping is
// smooth everywhere, so a drag that leaves the ball does not jerk.
glm::vec3 trackballPoint(glm::vec2 pixel, glm::ivec2 viewport)
{
    const glm::vec2 size = glm::max(glm::vec2(viewport), glm::vec2(1.0f));
    const float scale = std::min(size.x, size.y);
    const glm::vec2 p{(2.0f * pixel.x - size.x) / scale, (size.y - 2.0f * pixel.y) / scale};
    const float d2 = glm::dot(p, p);
    const float z = d2 <= 0.5f ? std::sqrt(1.0f - d2) : 0.5f / std::sqrt(d2);
    return glm::normalize(glm::vec3(p, z));
}

glm::quat fromBasis(glm::vec3 right, glm::vec3 up, glm::vec3 back)
{
    return glm::normalize(glm::quat_cast(glm::mat3(right, up, back)));
}

} // namespace

Camera::Camera() { setPreset(ViewPreset::Coronal); }

glm::vec3 Camera::eye() const { return m_pivot + m_orientation * glm::vec3(0.0f, 0.0f, m_distance); }
glm::vec3 Camera::forward() const { return m_orientation * glm::vec3(0.0f, 0.0f, -1.0f); }
glm::vec3 Camera::up() const { return m_orientation * glm::vec3(0.0f, 1.0f, 0.0f); }
glm::vec3 Camera::right() const { return m_orientation * glm::vec3(1.0f, 0.0f, 0.0f); }

glm::mat4 Camera::view() const
{
    return glm::mat4_cast(glm::conjugate(m_orientation)) * glm::translate(glm::mat4(1.0f), -eye());
}

glm::mat4 Camera::projection(float aspect) const
{
    // The clip planes hug the scene's bounding sphere (with room for a pivot
    // moved off centre) so the depth buffer's precision goes where the bone is.
    const float toScene = glm::length(eye() - m_sceneCentre);
    const float farPlane = toScene + 1.5f * m_sceneRadius;
    const float nearPlane = std::max(toScene - 1.5f * m_sceneRadius, nearestClip * m_sceneRadius);
    return glm::perspective(glm::radians(m_fovyDegrees), std::max(aspect, 1e-3f), nearPlane,
                            std::max(farPlane, nearPlane * 2.0f));
}

Ray Camera::rayThroughPixel(glm::vec2 pixel, glm::ivec2 viewport) const
{
    const glm::vec2 ndc = toNdc(pixel, viewport);
    const float tanHalf = std::tan(glm::radians(m_fovyDegrees) * 0.5f);
    const glm::vec3 eyeDirection{ndc.x * tanHalf * aspectOf(viewport), ndc.y * tanHalf, -1.0f};
    Ray ray;
    ray.origin = eye();
    ray.direction = glm::normalize(m_orientation * eyeDirection);
    return ray;
}

glm::vec3 Camera::project(glm::vec3 world, glm::ivec2 viewport) const
{
    const glm::vec4 clip = projection(aspectOf(viewport)) * view() * glm::vec4(world, 1.0f);
    const glm::vec3 ndc = glm::vec3(clip) / clip.w;
    return {(ndc.x + 1.0f) * 0.5f * static_cast<float>(viewport.x),
            (1.0f - ndc.y) * 0.5f * static_cast<float>(viewport.y), (ndc.z + 1.0f) * 0.5f};
}

void Camera::orbit(glm::vec2 fromPixel, glm::vec2 toPixel, glm::ivec2 viewport)
{
    const glm::vec3 a = trackballPoint(fromPixel, viewport);
    const glm::vec3 b = trackballPoint(toPixel, viewport);
    const glm::vec3 axis = glm::cross(a, b);
    const float axisLength = glm::length(axis);
    if (axisLength < 1e-7f) {
        return;
    }
    const float angle = std::atan2(axisLength, glm::dot(a, b));
    // The scene turns by `angle` about `axis` (eye space), so the camera turns back.
    const glm::quat sceneTurn = glm::angleAxis(angle, axis / axisLength);
    setOrientation(m_orientation * glm::conjugate(sceneTurn));
}

void Camera::pan(glm::vec2 fromPixel, glm::vec2 toPixel, glm::ivec2 viewport)
{
    const float worldPerPixel = 2.0f * m_distance * std::tan(glm::radians(m_fovyDegrees) * 0.5f) /
                                static_cast<float>(std::max(viewport.y, 1));
    const glm::vec2 delta = toPixel - fromPixel;
    m_pivot += (-right() * delta.x + up() * delta.y) * worldPerPixel;
}

void Camera::zoom(float factor)
{
    if (factor > 0.0f) {
        setDistance(m_distance / factor);
    }
}

void Camera::zoomToward(glm::vec3 point, float factor)
{
    if (factor <= 0.0f) {
        return;
    }
    // Scaling the eye and the pivot about the point by 1 / factor keeps the
    // orientation, so the point's direction from the eye (its pixel) is the
    // same. The eye stops at twice the nearest clip plane from the point, or
    // the point would vanish behind the near plane.
    const float minimum = 1e-3f * m_sceneRadius; // setDistance's limits
    const float distance = std::max(m_distance, minimum);
    float scale = std::min(std::max(1.0f / factor, minimum / distance), 100.0f * m_sceneRadius / distance);
    if (const float toPoint = glm::length(eye() - point); toPoint > 0.0f) {
        scale = std::max(scale, std::min(1.0f, 2.0f * nearestClip * m_sceneRadius / toPoint));
    }
    m_pivot = point + (m_pivot - point) * scale;
    m_distance *= scale;
}

glm::vec3 Camera::pointAtPivotDepth(glm::vec2 pixel, glm::ivec2 viewport) const
{
    const Ray ray = rayThroughPixel(pixel, viewport);
    const float along = glm::dot(ray.direction, forward()); // > 0: the ray goes into the view
    return ray.origin + ray.direction * (m_distance / std::max(along, 1e-6f));
}

void Camera::setDistance(float distance)
{
    m_distance = std::clamp(distance, 1e-3f * m_sceneRadius, 100.0f * m_sceneRadius);
}

void Camera::setOrientation(const glm::quat& orientation) { m_orientation = glm::normalize(orientation); }

void Camera::rotateX(float degrees)
{
    setOrientation(m_orientation * glm::angleAxis(glm::radians(degrees), glm::vec3(1, 0, 0)));
}

void Camera::rotateY(float degrees)
{
    setOrientation(m_orientation * glm::angleAxis(glm::radians(degrees), glm::vec3(0, 1, 0)));
}

float Camera::fittingDistance(float radius, float aspect) const
{
    const float halfFovy = glm::radians(m_fovyDegrees) * 0.5f;
    const float halfFovx = std::atan(std::tan(halfFovy) * std::max(aspect, 1e-3f));
    return 1.05f * radius / std::sin(std::min(halfFovy, halfFovx));
}

void Camera::frame(const Box& box, float aspect)
{
    m_sceneCentre = box.centre();
    m_sceneRadius = std::max(0.5f * box.diagonal(), 1e-3f);
    m_pivot = m_sceneCentre;
    setDistance(fittingDistance(m_sceneRadius, aspect));
}

void Camera::focus(const Box& box, float aspect)
{
    m_pivot = box.centre();
    setDistance(fittingDistance(std::max(0.5f * box.diagonal(), 1e-3f), aspect));
}

void Camera::setPreset(ViewPreset preset)
{
    // Columns: the screen's right, up, and the direction back toward the viewer.
    switch (preset) {
    case ViewPreset::Coronal: m_orientation = fromBasis({1, 0, 0}, {0, 0, 1}, {0, -1, 0}); break;
    case ViewPreset::Sagittal: m_orientation = fromBasis({0, 1, 0}, {0, 0, 1}, {1, 0, 0}); break;
    case ViewPreset::Axial: m_orientation = fromBasis({-1, 0, 0}, {0, -1, 0}, {0, 0, 1}); break;
    }
}

void Camera::opposite() { rotateY(180.0f); }

void Camera::setPivot(glm::vec3 point)
{
    // Keep the zoom at that point: the new distance is its depth in front of the eye.
    const float depth = glm::dot(point - eye(), forward());
    m_pivot = point;
    if (depth > 0.0f) {
        setDistance(depth);
    }
}

} // namespace platefit
