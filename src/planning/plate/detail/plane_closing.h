// The closing of a plane curve by a disk rolled along its outside (the left of
// its direction): the curve a beam that bends no tighter than the disk takes
// when pressed onto it. It follows convex stretches exactly and lies across
// every groove and concave corner the disk cannot enter: there it is the arc
// of the disk resting on both rims, or, where they are farther apart than the
// disk is wide, their chord.
#pragma once

#include <vector>

#include <glm/glm.hpp>

namespace platefit {

// A vertex this close inside the disk still counts as outside it: the chord
// error of a 0.25 mm spacing on a 1 mm circle, and the kinks of a mesh's facets.
inline constexpr float kClosingClearance = 0.008f; // mm

// One piece of the closing: the curve's vertex a itself (a == b), or what
// runs between vertices a and b, which the disk both touches.
struct ClosingPiece {
    std::size_t a = 0, b = 0;
    bool straight = false;  // their chord rather than the disk's arc
    glm::vec2 centre{0.0f}; // of the disk resting on both
};

// In order along the curve q (outward normals nu, arc lengths s), after its
// first vertex: each touched vertex and the piece before it. Only vertices
// within the arc length a groove of the disk's size spans are looked at
// together: the developed curve of a path that wraps round a thin bone may
// cross itself far along.
std::vector<ClosingPiece> closeCurve(const std::vector<glm::vec2>& q, const std::vector<glm::vec2>& nu,
                                     const std::vector<float>& s, float radius);

// A point strictly inside a piece between two vertices, about `spacing` from
// the next: where it is, the closing's outward normal there, and how far
// along the piece it is (0 at a, 1 at b).
struct ClosingPoint {
    glm::vec2 x{0.0f};
    glm::vec2 normal{0.0f, 1.0f};
    float w = 0.0f;
};
std::vector<ClosingPoint> innerPoints(const std::vector<glm::vec2>& q, const ClosingPiece& piece,
                                      float radius, float spacing);

} // namespace platefit
