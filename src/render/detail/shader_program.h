// A linked GLSL program built from the shaders embedded in the binary
// (shaders/*.vert|*.frag), with uniform setters by name.
#pragma once

#include <string_view>

#include <glad/gl.h>
#include <glm/glm.hpp>

#include "core/expected.h"

namespace platefit {

class ShaderProgram {
public:
    // Fails with the file name and the compiler's or linker's log.
    static Expected<ShaderProgram> fromEmbedded(std::string_view vertexFile, std::string_view fragmentFile);

    ~ShaderProgram();
    ShaderProgram(ShaderProgram&& other) noexcept;
    ShaderProgram& operator=(ShaderProgram&& other) noexcept;
    ShaderProgram(const ShaderProgram&) = delete;
    ShaderProgram& operator=(const ShaderProgram&) = delete;

    void use() const;
    // Setters act on the program in use; an unknown name is ignored by GL.
    void set(const char* name, float value) const;
    void set(const char* name, int value) const;
    void set(const char* name, glm::vec3 value) const;
    void set(const char* name, const glm::mat4& value) const;

private:
    explicit ShaderProgram(GLuint id) : m_id(id) {}
    GLuint m_id = 0;
};

} // namespace platefit
