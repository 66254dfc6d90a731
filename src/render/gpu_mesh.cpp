// Uploading a TriMesh as interleaved position/normal vertices and drawing it.
#include "render/gpu_mesh.h"

#include <cmath>
#include <string>
#include <utility>
#include <vector>

namespace platefit {

GpuMesh::~GpuMesh() { release(); }

GpuMesh::GpuMesh(GpuMesh&& other) noexcept
    : m_vao(std::exchange(other.m_vao, 0)), m_vertexBuffer(std::exchange(other.m_vertexBuffer, 0)),
      m_indexBuffer(std::exchange(other.m_indexBuffer, 0)),
      m_indexCount(std::exchange(other.m_indexCount, 0)),
      m_closedOutward(std::exchange(other.m_closedOutward, false)),
      m_hasGaps(std::exchange(other.m_hasGaps, false)), m_bounds(other.m_bounds)
{
}

GpuMesh& GpuMesh::operator=(GpuMesh&& other) noexcept
{
    if (this != &other) {
        release();
        m_vao = std::exchange(other.m_vao, 0);
        m_vertexBuffer = std::exchange(other.m_vertexBuffer, 0);
        m_indexBuffer = std::exchange(other.m_indexBuffer, 0);
        m_indexCount = std::exchange(other.m_indexCount, 0);
        m_closedOutward = std::exchange(other.m_closedOutward, false);
        m_hasGaps = std::exchange(other.m_hasGaps, false);
        m_bounds = other.m_bounds;
    }
    return *this;
}

void GpuMesh::release()
{
    if (m_vao != 0) {
        glDeleteVertexArrays(1, &m_vao);
        glDeleteBuffers(1, &m_vertexBuffer);
        glDeleteBuffers(1, &m_indexBuffer);
    }
    m_vao = m_vertexBuffer = m_indexBuffer = 0;
    m_indexCount = 0;
    m_closedOutward = false;
    m_hasGaps = false;
}

Status GpuMesh::upload(const TriMesh& mesh, Faces faces) { return upload(mesh, faces, {}); }

Status GpuMesh::upload(const TriMesh& mesh, Faces faces, std::span<const float> gaps)
{
    if (!gaps.empty() && gaps.size() != mesh.positions.size()) {
        return fail("cannot upload the mesh: " + std::to_string(gaps.size()) + " gaps for " +
                    std::to_string(mesh.positions.size()) + " vertices");
    }
    TriMesh withNormals;
    const TriMesh* source = &mesh;
    if (mesh.normals.size() != mesh.positions.size()) {
        withNormals = mesh;
        computeVertexNormals(withNormals);
        source = &withNormals;
    }
    const bool withGaps = !gaps.empty();
    const int stride = withGaps ? 8 : 6; // floats: position, normal (, gap, measured)
    std::vector<float> vertices;
    vertices.reserve(static_cast<std::size_t>(stride) * source->positions.size());
    for (std::size_t i = 0; i < source->positions.size(); ++i) {
        const glm::vec3& p = source->positions[i];
        const glm::vec3& n = source->normals[i];
        vertices.insert(vertices.end(), {p.x, p.y, p.z, n.x, n.y, n.z});
        if (withGaps) {
            const bool measured = !std::isnan(gaps[i]);
            vertices.insert(vertices.end(), {measured ? gaps[i] : 0.0f, measured ? 1.0f : 0.0f});
        }
    }

    if (m_vao == 0) {
        glGenVertexArrays(1, &m_vao);
        glGenBuffers(1, &m_vertexBuffer);
        glGenBuffers(1, &m_indexBuffer);
    }
    while (glGetError() != GL_NO_ERROR) {
        // Errors left by earlier calls must not be blamed on this upload.
    }
    glBindVertexArray(m_vao);
    glBindBuffer(GL_ARRAY_BUFFER, m_vertexBuffer);
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(vertices.size() * sizeof(float)), vertices.data(),
                 GL_STATIC_DRAW);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, m_indexBuffer);
    glBufferData(GL_ELEMENT_ARRAY_BUFFER,
                 static_cast<GLsizeiptr>(source->triangles.size() * sizeof(glm::uvec3)),
                 source->triangles.data(), GL_STATIC_DRAW);
    const GLsizei strideBytes = stride * static_cast<GLsizei>(sizeof(float));
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, strideBytes, nullptr);
    glEnableVertexAttribArray(1);
    glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, strideBytes,
                          reinterpret_cast<const void*>(3 * sizeof(float)));
    if (withGaps) {
        glEnableVertexAttribArray(2);
        glVertexAttribPointer(2, 2, GL_FLOAT, GL_FALSE, strideBytes,
                              reinterpret_cast<const void*>(6 * sizeof(float)));
    } else {
        glDisableVertexAttribArray(2); // a mesh uploaded again without gaps
    }
    glBindVertexArray(0);

    const GLenum error = glGetError();
    if (error != GL_NO_ERROR) {
        release();
        return fail(error == GL_OUT_OF_MEMORY
                        ? "cannot upload the mesh: the graphics card is out of memory"
                        : "cannot upload the mesh: OpenGL error " + std::to_string(error));
    }
    m_indexCount = static_cast<GLsizei>(3 * source->triangles.size());
    m_closedOutward = faces == Faces::ClosedOutward;
    m_hasGaps = withGaps;
    m_bounds = boundingBox(*source);
    return Done{};
}

void GpuMesh::draw() const
{
    if (m_indexCount == 0) {
        return;
    }
    glBindVertexArray(m_vao);
    glDrawElements(GL_TRIANGLES, m_indexCount, GL_UNSIGNED_INT, nullptr);
    glBindVertexArray(0);
}

} // namespace platefit
