// Lines of a width in pixels for a core profile (which draws lines one pixel
// wide only): segments widened on the CPU into camera-facing quads, as
// position and RGBA triangles for the guide program. The guides (span strips,
// screw axes) and the fragment handle's rings use it.
#pragma once

#include <algorithm>
#include <cmath>
#include <vector>

#include <glm/glm.hpp>

#include "render/camera.h"

namespace platefit {

// Widens segments into camera-facing quads of a fixed width in pixels.
class LineBuilder {
public:
    LineBuilder(const Camera& camera, glm::ivec2 viewSize)
        : m_eye(camera.eye()), m_forward(camera.forward()),
          m_mmPerPixelPerDepth(2.0f * std::tan(glm::radians(camera.fovyDegrees()) * 0.5f) /
                               static_cast<float>(std::max(1, viewSize.y)))
    {
    }

    void add(glm::vec3 a, glm::vec3 b, glm::vec3 colour, float widthPixels)
    {
        const glm::vec3 along = b - a;
        if (glm::length(along) < 1e-6f) {
            return;
        }
        const glm::vec3 sideA = side(a, along, widthPixels);
        const glm::vec3 sideB = side(b, along, widthPixels);
        if (sideA == glm::vec3(0.0f) || sideB == glm::vec3(0.0f)) {
            return; // seen end-on: nothing to draw
        }
        for (const glm::vec3& p : {a - sideA, a + sideA, b + sideB, a - sideA, b + sideB, b - sideB}) {
            m_vertices.insert(m_vertices.end(), {p.x, p.y, p.z, colour.r, colour.g, colour.b, 1.0f});
        }
    }

    // A closed polyline: each point to the next, the last back to the first.
    void addLoop(const std::vector<glm::vec3>& points, glm::vec3 colour, float widthPixels)
    {
        for (std::size_t i = 0; i < points.size(); ++i) {
            add(points[i], points[(i + 1) % points.size()], colour, widthPixels);
        }
    }

    const std::vector<float>& vertices() const { return m_vertices; }
    void clear() { m_vertices.clear(); }

private:
    glm::vec3 side(glm::vec3 p, glm::vec3 along, float widthPixels) const
    {
        const glm::vec3 across = glm::cross(along, p - m_eye);
        const float length = glm::length(across);
        if (length < 1e-9f) {
            return glm::vec3(0.0f);
        }
        const float depth = std::max(glm::dot(p - m_eye, m_forward), 1e-3f);
        return (0.5f * widthPixels * m_mmPerPixelPerDepth * depth / length) * across;
    }

    glm::vec3 m_eye;
    glm::vec3 m_forward;
    float m_mmPerPixelPerDepth;
    std::vector<float> m_vertices;
};

} // namespace platefit
