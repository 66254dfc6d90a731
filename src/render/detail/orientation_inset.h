// The orientation inset's geometry: patient axes (L/R red, A/P green, S/I blue,
// for a mesh with +x left, -y anterior, z superior) with stroke letters at their
// tips, turned as the camera turns, on a dark translucent disc. Pure math, so it
// is built on the CPU each frame and drawn as flat triangles.
#pragma once

#include <vector>

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

namespace platefit {

// Floats per vertex in the result: x, y (normalized device coordinates of the
// inset's square viewport), r, g, b, a.
inline constexpr int insetVertexFloats = 6;

// Triangles, back to front, for an inset of sizePixels square seen by a camera
// whose eye-to-world rotation is `orientation`.
std::vector<float> orientationInsetTriangles(const glm::quat& orientation, float sizePixels);

} // namespace platefit
