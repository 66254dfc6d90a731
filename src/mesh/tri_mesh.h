// The triangle mesh every layer shares: indexed positions in mm, triangles, and
// (once computed) one area-weighted normal per vertex.
#pragma once

#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

#include <glm/glm.hpp>

namespace platefit {

struct Box {
    glm::vec3 min{0.0f};
    glm::vec3 max{0.0f};

    glm::vec3 centre() const { return 0.5f * (min + max); }
    glm::vec3 size() const { return max - min; }
    float diagonal() const { return glm::length(max - min); }

    // The box of nothing (inverted): the first point included makes it.
    static Box none()
    {
        return {glm::vec3(std::numeric_limits<float>::max()),
                glm::vec3(std::numeric_limits<float>::lowest())};
    }
    void include(const glm::vec3& p)
    {
        min = glm::min(min, p);
        max = glm::max(max, p);
    }
    // Also for a box of nothing, which adds nothing.
    void include(const Box& other)
    {
        min = glm::min(min, other.min);
        max = glm::max(max, other.max);
    }
};

struct TriMesh {
    std::vector<glm::vec3> positions;
    std::vector<glm::uvec3> triangles;
    // Empty, or one unit normal per position (see computeVertexNormals).
    std::vector<glm::vec3> normals;

    bool empty() const { return triangles.empty(); }
};

// What cleaning needs to know of a mesh: the bounds of the positions its
// triangles use, and the smallest length of a triangle's area vector (0 when
// not known). The welder finds both as it goes (welder.h).
struct MeshExtent {
    Box bounds;
    float smallestDoubleArea = 0.0f;
};

// A welded mesh, with vertex normals (as computeVertexNormals makes them),
// and its extent (every position is used).
struct WeldedMesh {
    TriMesh mesh;
    MeshExtent extent;
};

// Bounding box of the positions used by triangles (all positions when there are none).
Box boundingBox(const TriMesh& mesh);

// Twice the area times the unit normal of the triangle a, b, c (counter-clockwise is front).
inline glm::vec3 doubleAreaVector(const glm::vec3& a, const glm::vec3& b, const glm::vec3& c)
{
    return glm::cross(b - a, c - a);
}

// doubleAreaVector of triangle t.
glm::vec3 triangleAreaNormal(const TriMesh& mesh, std::size_t t);

// A vertex normal from the sum of its triangles' area vectors: +Z when they
// add up to nothing, so the normal is always unit length.
inline glm::vec3 unitOrUp(const glm::vec3& sum)
{
    const float length = glm::length(sum);
    return length > 0.0f ? sum / length : glm::vec3(0.0f, 0.0f, 1.0f);
}

// Fills mesh.normals with area-weighted vertex normals; a vertex of no
// (non-degenerate) triangle gets +Z so the normal is always unit length.
void computeVertexNormals(TriMesh& mesh);

// Merges vertices with bit-identical positions (an STL file repeats every corner)
// and drops unused ones. Returns how many vertices were removed. The normals
// are computed again (as computeVertexNormals does).
std::size_t weldIdenticalPositions(TriMesh& mesh);
// The same weld of a copy, with the extent of its positions and triangles
// found on the way (so removeDegenerateTriangles can skip a clean mesh).
WeldedMesh weld(const TriMesh& mesh);

// Removes triangles that repeat a vertex index or have (near) zero area,
// relative to the size of the bounds. Returns the number removed; the others
// keep their order. Nothing is looked at when the extent's smallest area
// vector is already longer than that.
std::size_t removeDegenerateTriangles(TriMesh& mesh, const MeshExtent& extent);

// Appends b to a (indices of b shifted).
void appendMesh(TriMesh& a, const TriMesh& b);

// Multiplies every position by factor.
void scaleMesh(TriMesh& mesh, float factor);

} // namespace platefit
