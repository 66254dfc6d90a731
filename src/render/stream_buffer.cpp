// Per-frame vertex data for the small things the scene draws besides meshes.
#include "render/detail/stream_buffer.h"

#include <utility>

namespace platefit {

StreamBuffer::StreamBuffer(std::initializer_list<int> components)
{
    glGenVertexArrays(1, &m_vao);
    glGenBuffers(1, &m_buffer);
    glBindVertexArray(m_vao);
    glBindBuffer(GL_ARRAY_BUFFER, m_buffer);
    for (int count : components) {
        m_strideFloats += count;
    }
    GLuint attribute = 0;
    GLsizei offset = 0;
    for (int count : components) {
        glEnableVertexAttribArray(attribute);
        glVertexAttribPointer(attribute, count, GL_FLOAT, GL_FALSE,
                              m_strideFloats * static_cast<GLsizei>(sizeof(float)),
                              reinterpret_cast<const void*>(offset * sizeof(float)));
        ++attribute;
        offset += count;
    }
    glBindVertexArray(0);
}

StreamBuffer::~StreamBuffer()
{
    if (m_vao != 0) {
        glDeleteVertexArrays(1, &m_vao);
        glDeleteBuffers(1, &m_buffer);
    }
}

StreamBuffer::StreamBuffer(StreamBuffer&& other) noexcept
    : m_vao(std::exchange(other.m_vao, 0)), m_buffer(std::exchange(other.m_buffer, 0)),
      m_strideFloats(other.m_strideFloats), m_vertexCount(std::exchange(other.m_vertexCount, 0))
{
}

StreamBuffer& StreamBuffer::operator=(StreamBuffer&& other) noexcept
{
    std::swap(m_vao, other.m_vao);
    std::swap(m_buffer, other.m_buffer);
    std::swap(m_strideFloats, other.m_strideFloats);
    std::swap(m_vertexCount, other.m_vertexCount);
    return *this;
}

void StreamBuffer::upload(std::span<const float> data)
{
    glBindBuffer(GL_ARRAY_BUFFER, m_buffer);
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(data.size_bytes()), data.data(), GL_STREAM_DRAW);
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    m_vertexCount = static_cast<GLsizei>(data.size()) / m_strideFloats;
}

void StreamBuffer::draw(GLenum mode, GLint first, GLsizei count) const
{
    if (count <= 0) {
        return;
    }
    glBindVertexArray(m_vao);
    glDrawArrays(mode, first, count);
    glBindVertexArray(0);
}

} // namespace platefit
