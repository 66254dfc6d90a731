// The viewer's camera: pure math, no GL. An orbit camera around a pivot whose
// orientation is a quaternion turned by a virtual trackball, so it never flips at
// the poles. Pixels are measured from the top-left corner of the 3D view (x right,
// y down); depths are window depths in [0, 1] as the depth buffer holds them.
#pragma once

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

#include "mesh/ray.h"
#include "mesh/tri_mesh.h"

namespace platefit {

// Standard views of a mesh that has z superior and -y anterior.
enum class ViewPreset {
    Coronal,  // from anterior: looking along +y, z up
    Sagittal, // from the patient's left (+x): looking along -x, z up
    Axial,    // from superior: looking along -z, anterior up in the image
};

class Camera {
public:
    Camera();

    // World-to-eye and eye-to-clip transforms (OpenGL conventions).
    glm::mat4 view() const;
    glm::mat4 projection(float aspect) const;

    // The ray from the eye through a position in pixels (unit direction). Pixel
    // positions are continuous: pixel (i, j) covers [i, i+1) x [j, j+1).
    Ray rayThroughPixel(glm::vec2 pixel, glm::ivec2 viewport) const;
    // A world point in pixels (x right, y down from the top-left) and window depth.
    glm::vec3 project(glm::vec3 world, glm::ivec2 viewport) const;

    // Trackball: the point under fromPixel follows the mouse to toPixel.
    void orbit(glm::vec2 fromPixel, glm::vec2 toPixel, glm::ivec2 viewport);
    // Moves the pivot so the plane through it follows the mouse.
    void pan(glm::vec2 fromPixel, glm::vec2 toPixel, glm::ivec2 viewport);
    // factor > 1 moves closer (distance / factor).
    void zoom(float factor);
    // Zooms toward a world point: it stays at the same pixel (the view scales
    // about it), so whatever is under the cursor stays under it.
    void zoomToward(glm::vec3 point, float factor);
    // The point under a pixel at the pivot's depth, for zooming toward the
    // cursor where no surface is hit.
    glm::vec3 pointAtPivotDepth(glm::vec2 pixel, glm::ivec2 viewport) const;
    // Turns the camera about the pivot, about the screen's horizontal (rotateX:
    // positive tilts the view up) or vertical (rotateY: positive swings it left) axis.
    void rotateX(float degrees);
    void rotateY(float degrees);

    // View all: pivot at the box centre, distance so its bounding sphere fits
    // (aspect = width / height of the view), and clip planes for that scene size.
    void frame(const Box& box, float aspect = 1.0f);
    // Looks at a part of the scene (a plate): the pivot at the box's centre and
    // the distance that fits it, the orientation and the clip planes (the
    // scene's size, set by frame()) kept, so the rest of the bone stays drawn.
    void focus(const Box& box, float aspect = 1.0f);
    void setPreset(ViewPreset preset);
    // The same view from the other side (half a turn about the screen's vertical).
    void opposite();
    // Orbit about this point from now on: it moves to the middle of the view,
    // the orientation stays and so does the zoom at that point.
    void setPivot(glm::vec3 point);

    glm::vec3 pivot() const { return m_pivot; }
    float distance() const { return m_distance; }
    void setDistance(float distance);
    const glm::quat& orientation() const { return m_orientation; } // eye-to-world
    void setOrientation(const glm::quat& orientation);
    float fovyDegrees() const { return m_fovyDegrees; }
    glm::vec3 eye() const;
    glm::vec3 forward() const; // unit, from the eye toward the pivot
    glm::vec3 up() const;      // unit, the screen's up in world space
    glm::vec3 right() const;   // unit, the screen's right in world space
    // Size of the scene the clip planes must hold (set by frame()).
    float sceneRadius() const { return m_sceneRadius; }

private:
    // The distance at which a bounding sphere of this radius fills the view.
    float fittingDistance(float radius, float aspect) const;

    glm::vec3 m_pivot{0.0f};
    float m_distance = 100.0f;
    glm::quat m_orientation{1.0f, 0.0f, 0.0f, 0.0f};
    float m_fovyDegrees = 30.0f;
    float m_sceneRadius = 50.0f;
    glm::vec3 m_sceneCentre{0.0f};
};

} // namespace platefit
