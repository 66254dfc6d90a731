// A triangle mesh on the GPU: one VAO with interleaved positions and normals and
// a 32-bit index buffer. Create, draw and destroy it with its context current.
#pragma once

#include <cstddef>
#include <span>

#include <glad/gl.h>

#include "core/expected.h"
#include "mesh/tri_mesh.h"

namespace platefit {

// Which faces of a mesh can be seen: a closed, outward-oriented shell's back
// faces only from inside, so the renderer culls them (the bone's and the
// plates' fill cost under llvmpipe drops by a third); an open mesh shows both
// sides. The caller knows (see facesOf for a mesh of unknown shape).
enum class Faces { ClosedOutward, TwoSided };

class GpuMesh {
public:
    GpuMesh() = default;
    ~GpuMesh();
    GpuMesh(GpuMesh&& other) noexcept;
    GpuMesh& operator=(GpuMesh&& other) noexcept;
    GpuMesh(const GpuMesh&) = delete;
    GpuMesh& operator=(const GpuMesh&) = delete;

    // Replaces the contents with the mesh as it is given (its triangle order
    // too); vertex normals are computed when it has none.
    Status upload(const TriMesh& mesh, Faces faces);
    // The same with a gap to the bone (mm) for every vertex, to colour a plate by
    // (shellVertexGaps; NaN: not measured). Fails when the counts differ.
    Status upload(const TriMesh& mesh, Faces faces, std::span<const float> gaps);
    // Draws the triangles with attribute 0 = position, 1 = normal and, when
    // uploaded with gaps, 2 = (gap in mm, 1) or (0, 0) where not measured.
    void draw() const;

    bool empty() const { return m_indexCount == 0; }
    // Uploaded as a closed, outward-oriented shell: the renderer culls its back faces.
    bool closedOutward() const { return m_closedOutward; }
    bool hasGaps() const { return m_hasGaps; }
    std::size_t triangleCount() const { return m_indexCount / 3; }
    const Box& bounds() const { return m_bounds; }

private:
    void release();

    GLuint m_vao = 0;
    GLuint m_vertexBuffer = 0;
    GLuint m_indexBuffer = 0;
    GLsizei m_indexCount = 0;
    bool m_closedOutward = false;
    bool m_hasGaps = false;
    Box m_bounds;
};

} // namespace platefit
