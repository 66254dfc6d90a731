// Compiling and linking the embedded GLSL sources.
#include "render/detail/shader_program.h"

#include <algorithm>
#include <string>
#include <utility>

#include <glm/gtc/type_ptr.hpp>

namespace platefit::embedded {
std::string_view shaders(std::string_view fileName); // written by platefit_embed
}

namespace platefit {
namespace {

std::string infoLog(GLuint object, bool isProgram)
{
    GLint length = 0;
    if (isProgram) {
        glGetProgramiv(object, GL_INFO_LOG_LENGTH, &length);
    } else {
        glGetShaderiv(object, GL_INFO_LOG_LENGTH, &length);
    }
    std::string log(static_cast<std::size_t>(std::max(length, 1)), '\0');
    if (isProgram) {
        glGetProgramInfoLog(object, length, nullptr, log.data());
    } else {
        glGetShaderInfoLog(object, length, nullptr, log.data());
    }
    return log.c_str();
}

Expected<GLuint> compile(GLenum stage, std::string_view fileName)
{
    const std::string_view source = embedded::shaders(fileName);
    if (source.empty()) {
        return fail("shader '" + std::string(fileName) + "' is not built into the program");
    }
    const GLuint shader = glCreateShader(stage);
    const GLchar* text = source.data();
    const auto length = static_cast<GLint>(source.size());
    glShaderSource(shader, 1, &text, &length);
    glCompileShader(shader);
    GLint compiled = GL_FALSE;
    glGetShaderiv(shader, GL_COMPILE_STATUS, &compiled);
    if (compiled != GL_TRUE) {
        const std::string log = infoLog(shader, false);
        glDeleteShader(shader);
        return fail("shader '" + std::string(fileName) + "' does not compile: " + log);
    }
    return shader;
}

} // namespace

Expected<ShaderProgram> ShaderProgram::fromEmbedded(std::string_view vertexFile,
                                                    std::string_view fragmentFile)
{
    auto vertex = compile(GL_VERTEX_SHADER, vertexFile);
    if (!vertex) {
        return fail(vertex.error());
    }
    auto fragment = compile(GL_FRAGMENT_SHADER, fragmentFile);
    if (!fragment) {
        glDeleteShader(*vertex);
        return fail(fragment.error());
    }
    ShaderProgram program(glCreateProgram());
    glAttachShader(program.m_id, *vertex);
    glAttachShader(program.m_id, *fragment);
    glLinkProgram(program.m_id);
    glDeleteShader(*vertex);
    glDeleteShader(*fragment);
    GLint linked = GL_FALSE;
    glGetProgramiv(program.m_id, GL_LINK_STATUS, &linked);
    if (linked != GL_TRUE) {
        return fail("shaders '" + std::string(vertexFile) + "' and '" + std::string(fragmentFile) +
                    "' do not link: " + infoLog(program.m_id, true));
    }
    return program;
}

ShaderProgram::~ShaderProgram()
{
    if (m_id != 0) {
        glDeleteProgram(m_id);
    }
}

ShaderProgram::ShaderProgram(ShaderProgram&& other) noexcept : m_id(std::exchange(other.m_id, 0)) {}

ShaderProgram& ShaderProgram::operator=(ShaderProgram&& other) noexcept
{
    std::swap(m_id, other.m_id);
    return *this;
}

void ShaderProgram::use() const { glUseProgram(m_id); }

void ShaderProgram::set(const char* name, float value) const
{
    glUniform1f(glGetUniformLocation(m_id, name), value);
}

void ShaderProgram::set(const char* name, int value) const
{
    glUniform1i(glGetUniformLocation(m_id, name), value);
}

void ShaderProgram::set(const char* name, glm::vec3 value) const
{
    glUniform3fv(glGetUniformLocation(m_id, name), 1, glm::value_ptr(value));
}

void ShaderProgram::set(const char* name, const glm::mat4& value) const
{
    glUniformMatrix4fv(glGetUniformLocation(m_id, name), 1, GL_FALSE, glm::value_ptr(value));
}

} // namespace platefit
