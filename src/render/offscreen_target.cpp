// Offscreen framebuffers: a multisampled draw buffer resolved by a blit into a
// plain RGBA8 texture, or that texture drawn into directly when there is no
// multisampling.
#include "render/offscreen_target.h"

#include <algorithm>
#include <cstring>
#include <string>
#include <utility>

namespace platefit {
namespace {

// Restores the framebuffer bindings a helper changes, so callers keep theirs.
class FramebufferBindingGuard {
public:
    FramebufferBindingGuard()
    {
        glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &m_draw);
        glGetIntegerv(GL_READ_FRAMEBUFFER_BINDING, &m_read);
    }
    ~FramebufferBindingGuard()
    {
        glBindFramebuffer(GL_DRAW_FRAMEBUFFER, static_cast<GLuint>(m_draw));
        glBindFramebuffer(GL_READ_FRAMEBUFFER, static_cast<GLuint>(m_read));
    }
    FramebufferBindingGuard(const FramebufferBindingGuard&) = delete;
    FramebufferBindingGuard& operator=(const FramebufferBindingGuard&) = delete;

private:
    GLint m_draw = 0;
    GLint m_read = 0;
};

GLuint makeRenderbuffer(GLenum format, glm::ivec2 size, int samples)
{
    GLuint buffer = 0;
    glGenRenderbuffers(1, &buffer);
    glBindRenderbuffer(GL_RENDERBUFFER, buffer);
    if (samples > 1) {
        glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, format, size.x, size.y);
    } else {
        glRenderbufferStorage(GL_RENDERBUFFER, format, size.x, size.y);
    }
    glBindRenderbuffer(GL_RENDERBUFFER, 0);
    return buffer;
}

} // namespace

Expected<OffscreenTarget> OffscreenTarget::create(glm::ivec2 size, int samples)
{
    GLint maxSize = 0;
    glGetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &maxSize);
    if (size.x <= 0 || size.y <= 0 || size.x > maxSize || size.y > maxSize) {
        return fail("cannot make an offscreen image of " + std::to_string(size.x) + " x " +
                    std::to_string(size.y) + " pixels (the limit is " + std::to_string(maxSize) + ")");
    }
    GLint maxSamples = 0;
    glGetIntegerv(GL_MAX_SAMPLES, &maxSamples);

    FramebufferBindingGuard guard;
    OffscreenTarget target;
    target.m_size = size;
    target.m_samples = std::clamp(samples, 0, static_cast<int>(maxSamples));
    if (target.m_samples == 1) {
        target.m_samples = 0;
    }

    glGenTextures(1, &target.m_resolveColor);
    glBindTexture(GL_TEXTURE_2D, target.m_resolveColor);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, size.x, size.y, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    glBindTexture(GL_TEXTURE_2D, 0);
    glGenFramebuffers(1, &target.m_resolveFramebuffer);
    glBindFramebuffer(GL_FRAMEBUFFER, target.m_resolveFramebuffer);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, target.m_resolveColor, 0);

    target.m_drawDepth = makeRenderbuffer(GL_DEPTH_COMPONENT24, size, target.m_samples);
    if (target.m_samples > 1) {
        target.m_drawColor = makeRenderbuffer(GL_RGBA8, size, target.m_samples);
        glGenFramebuffers(1, &target.m_drawFramebuffer);
        glBindFramebuffer(GL_FRAMEBUFFER, target.m_drawFramebuffer);
        glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, target.m_drawColor);
    } else {
        target.m_drawFramebuffer = target.m_resolveFramebuffer;
    }
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, target.m_drawDepth);
    const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
    if (status != GL_FRAMEBUFFER_COMPLETE) {
        return fail("cannot make an offscreen image: the framebuffer is incomplete (status " +
                    std::to_string(status) + ")");
    }
    return target;
}

OffscreenTarget::~OffscreenTarget() { release(); }

OffscreenTarget::OffscreenTarget(OffscreenTarget&& other) noexcept
    : m_size(other.m_size), m_samples(other.m_samples),
      m_drawFramebuffer(std::exchange(other.m_drawFramebuffer, 0)),
      m_drawColor(std::exchange(other.m_drawColor, 0)), m_drawDepth(std::exchange(other.m_drawDepth, 0)),
      m_resolveFramebuffer(std::exchange(other.m_resolveFramebuffer, 0)),
      m_resolveColor(std::exchange(other.m_resolveColor, 0))
{
}

OffscreenTarget& OffscreenTarget::operator=(OffscreenTarget&& other) noexcept
{
    if (this != &other) {
        release();
        m_size = other.m_size;
        m_samples = other.m_samples;
        m_drawFramebuffer = std::exchange(other.m_drawFramebuffer, 0);
        m_drawColor = std::exchange(other.m_drawColor, 0);
        m_drawDepth = std::exchange(other.m_drawDepth, 0);
        m_resolveFramebuffer = std::exchange(other.m_resolveFramebuffer, 0);
        m_resolveColor = std::exchange(other.m_resolveColor, 0);
    }
    return *this;
}

void OffscreenTarget::release()
{
    if (m_drawFramebuffer != 0 && m_drawFramebuffer != m_resolveFramebuffer) {
        glDeleteFramebuffers(1, &m_drawFramebuffer);
    }
    if (m_resolveFramebuffer != 0) {
        glDeleteFramebuffers(1, &m_resolveFramebuffer);
    }
    if (m_drawColor != 0) {
        glDeleteRenderbuffers(1, &m_drawColor);
    }
    if (m_drawDepth != 0) {
        glDeleteRenderbuffers(1, &m_drawDepth);
    }
    if (m_resolveColor != 0) {
        glDeleteTextures(1, &m_resolveColor);
    }
    m_drawFramebuffer = m_resolveFramebuffer = m_drawColor = m_drawDepth = m_resolveColor = 0;
}

void OffscreenTarget::bind() const
{
    glBindFramebuffer(GL_FRAMEBUFFER, m_drawFramebuffer);
    glViewport(0, 0, m_size.x, m_size.y);
}

void OffscreenTarget::bindDefault() { glBindFramebuffer(GL_FRAMEBUFFER, 0); }

void OffscreenTarget::resolve() const
{
    if (m_drawFramebuffer == m_resolveFramebuffer) {
        return;
    }
    FramebufferBindingGuard guard;
    glBindFramebuffer(GL_READ_FRAMEBUFFER, m_drawFramebuffer);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, m_resolveFramebuffer);
    glBlitFramebuffer(0, 0, m_size.x, m_size.y, 0, 0, m_size.x, m_size.y, GL_COLOR_BUFFER_BIT, GL_NEAREST);
}

std::vector<std::uint8_t> readFramebufferPixels(glm::ivec2 size)
{
    const std::size_t rowBytes = static_cast<std::size_t>(std::max(size.x, 0)) * 4;
    const auto rows = static_cast<std::size_t>(std::max(size.y, 0));
    std::vector<std::uint8_t> bottomUp(rowBytes * rows);
    glPixelStorei(GL_PACK_ALIGNMENT, 4);
    glReadPixels(0, 0, size.x, size.y, GL_RGBA, GL_UNSIGNED_BYTE, bottomUp.data());
    std::vector<std::uint8_t> topDown(bottomUp.size());
    for (std::size_t row = 0; row < rows; ++row) {
        std::memcpy(topDown.data() + row * rowBytes, bottomUp.data() + (rows - 1 - row) * rowBytes, rowBytes);
    }
    return topDown;
}

std::vector<std::uint8_t> OffscreenTarget::readPixels() const
{
    resolve();
    FramebufferBindingGuard guard;
    glBindFramebuffer(GL_READ_FRAMEBUFFER, m_resolveFramebuffer);
    return readFramebufferPixels(m_size);
}

} // namespace platefit
