// A small vertex buffer re-filled every frame (markers, the orientation inset):
// interleaved float attributes 0, 1, ... with the given component counts.
#pragma once

#include <initializer_list>
#include <span>
#include <vector>

#include <glad/gl.h>

namespace platefit {

class StreamBuffer {
public:
    explicit StreamBuffer(std::initializer_list<int> components);
    ~StreamBuffer();
    StreamBuffer(StreamBuffer&& other) noexcept;
    StreamBuffer& operator=(StreamBuffer&& other) noexcept;
    StreamBuffer(const StreamBuffer&) = delete;
    StreamBuffer& operator=(const StreamBuffer&) = delete;

    // data holds whole vertices (a multiple of the stride in floats).
    void upload(std::span<const float> data);
    void draw(GLenum mode, GLint first, GLsizei count) const;
    GLsizei vertexCount() const { return m_vertexCount; }

private:
    GLuint m_vao = 0;
    GLuint m_buffer = 0;
    GLsizei m_strideFloats = 0;
    GLsizei m_vertexCount = 0;
};

} // namespace platefit
