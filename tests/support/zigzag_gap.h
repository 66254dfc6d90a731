// A fracture gap that zigzags, cut into a bone surface and described
// analytically: a band across a plate's path whose middle line is a triangle
// wave and whose width swings (another triangle wave) between two bounds, a
// prism along the bone's normal at the gap's middle. A test asks the band, not
// the code under test, whether a point lies over the missing bone.
#pragma once

#include <utility>

#include "mesh/tri_mesh.h"

namespace platefit::test {

// Coordinates in the frame of the bone at `centre`: u along the plate's path,
// v across it (along the fracture), n out of the bone.
struct ZigzagBand {
    glm::vec3 centre{0.0f}; // on the bone: the gap's middle under the plate's path
    glm::vec3 normal{0.0f, 0.0f, 1.0f};
    glm::vec3 along{1.0f, 0.0f,
                    0.0f};  // unit, perpendicular to normal: the path runs across the band along it
    float amplitude = 1.0f; // the middle line swings u = +-amplitude
    float period = 4.0f;    // and repeats every `period` mm of v
    float narrowest = 2.0f; // the width swings between these (mm)
    float widest = 4.0f;
    float widthPeriod = 7.0f;
    float widthPhase = 0.0f;  // v of a mean width where it widens
    float halfLength = 12.0f; // the band runs |v| <= halfLength
    float depth = 6.0f;       // bone is removed only within |n| <= depth (the bone behind stays)

    glm::vec3 across() const { return glm::cross(normal, along); }
    glm::vec3 local(const glm::vec3& p) const; // (u, v, n)
    float middleAt(float v) const;
    float widthAt(float v) const;
    // Inside the band by at least `inset` mm along u (a negative inset: within
    // -inset of it), within its length and depth.
    bool contains(const glm::vec3& p, float inset = 0.0f) const;
    // The least and the most u the band covers over v in [vFrom, vTo].
    std::pair<float, float> extentAlong(float vFrom, float vTo) const;
};

// A band at `centre` with `normal`, its path direction `along` made
// perpendicular to the normal; the rest of its parameters as ZigzagBand's.
ZigzagBand zigzagAt(const glm::vec3& centre, const glm::vec3& normal, const glm::vec3& along);

// The mesh, refined near the band (every triangle with a corner within
// `refineRadius` of its centre split until no edge is longer than
// `finestEdge`, neighbours split to match, so no crack opens), without every
// triangle that meets the band: no point of what is left lies in it, and what
// is removed reaches at most one refined triangle beyond it. Vertex normals
// recomputed; the result is open.
TriMesh withoutZigzag(const TriMesh& mesh, const ZigzagBand& band, float refineRadius, float finestEdge);

} // namespace platefit::test
