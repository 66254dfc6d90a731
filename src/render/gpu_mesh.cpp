// Uploading a TriMesh as interleaved position/normal vertices and drawing it.
#include "render/gpu_mesh.h"

#include <string>
#include <utility>
#include <vector>

namespace platefit {

GpuMesh::~GpuMesh() { release(); }

GpuMesh::GpuMesh(GpuMesh&& other) noexcept
    : m_vao(std::exchange(other.m_vao, 0)), m_vertexBuffer(std::exchange(other.m_vertexBuffer, 0)),
      m_indexBuffer(std::exchange(other.m_indexBuffer, 0)),
      m_indexCount(std::exchange(other.m_indexCount, 0)),
      m_closedOutward(std::exchange(other.m_closedOutward, false)), m_bounds(other.m_bounds)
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
}

Status GpuMesh::upload(const TriMesh& mesh, Faces faces)
{
    TriMesh withNormals;
    const TriMesh* source = &mesh;
    if (mesh.normals.size() != mesh.positions.size()) {
        withNormals = mesh;
        computeVertexNormals(withNormals);
        source = &withNormals;
    }
    std::vector<glm::vec3> vertices;
    vertices.reserve(2 * source->positions.size());
    for (std::size_t i = 0; i < source->positions.size(); ++i) {
        vertices.push_back(source->positions[i]);
        vertices.push_back(source->normals[i]);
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
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(vertices.size() * sizeof(glm::vec3)),
                 vertices.data(), GL_STATIC_DRAW);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, m_indexBuffer);
    glBufferData(GL_ELEMENT_ARRAY_BUFFER,
                 static_cast<GLsizeiptr>(source->triangles.size() * sizeof(glm::uvec3)),
                 source->triangles.data(), GL_STATIC_DRAW);
    constexpr GLsizei stride = 2 * sizeof(glm::vec3);
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, stride, nullptr);
    glEnableVertexAttribArray(1);
    glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<const void*>(sizeof(glm::vec3)));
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
