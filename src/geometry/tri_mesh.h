// The triangle mesh every layer shares: indexed positions in mm, triangles, and
// (once computed) one area-weighted normal per vertex.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

namespace platefit {

struct Box {
    glm::vec3 min{0.0f};
    glm::vec3 max{0.0f};

    glm::vec3 center() const { return 0.5f * (min + max); }
    glm::vec3 size() const { return max - min; }
    float diagonal() const { return glm::length(max - min); }
};

struct TriMesh {
    std::vector<glm::vec3> positions;
    std::vector<glm::uvec3> triangles;
    // Empty, or one unit normal per position (see computeVertexNormals).
    std::vector<glm::vec3> normals;

    bool empty() const { return triangles.empty(); }
};

// Bounding box of the positions used by triangles (all positions when there are none).
Box boundingBox(const TriMesh& mesh);

// Twice the area times the unit normal of triangle t (counter-clockwise is front).
glm::vec3 triangleAreaNormal(const TriMesh& mesh, std::size_t t);

// Fills mesh.normals with area-weighted vertex normals; a vertex of no
// (non-degenerate) triangle gets +Z so the normal is always unit length.
void computeVertexNormals(TriMesh& mesh);

// Merges vertices with bit-identical positions (an STL file repeats every corner)
// and drops unused ones. Returns how many vertices were removed. Normals are cleared.
std::size_t weldIdenticalPositions(TriMesh& mesh);

// Removes triangles that repeat a vertex index or have (near) zero area,
// relative to the size of the mesh's bounds (boundingBox). Returns the number
// removed; the others keep their order.
std::size_t removeDegenerateTriangles(TriMesh& mesh, const Box& bounds);

// Appends b to a (indices of b shifted).
void appendMesh(TriMesh& a, const TriMesh& b);

// Multiplies every position by factor.
void scaleMesh(TriMesh& mesh, float factor);

} // namespace platefit
