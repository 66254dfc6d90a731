// An offscreen framebuffer (colour + depth, multisampled with a resolve when
// samples > 1) for tests, plate thumbnails and screenshots.
#pragma once

#include <cstdint>
#include <vector>

#include <glad/gl.h>
#include <glm/glm.hpp>

#include "core/expected.h"

namespace platefit {

// RGBA8 of the lower-left `size` pixels of the framebuffer bound for reading
// (the window's back buffer, say, for a screenshot), top row first.
std::vector<std::uint8_t> readFramebufferPixels(glm::ivec2 size);

class OffscreenTarget {
public:
    // samples is clamped to what the context offers (GL_MAX_SAMPLES); 0 or 1: none.
    static Expected<OffscreenTarget> create(glm::ivec2 size, int samples = 4);

    ~OffscreenTarget();
    OffscreenTarget(OffscreenTarget&& other) noexcept;
    OffscreenTarget& operator=(OffscreenTarget&& other) noexcept;
    OffscreenTarget(const OffscreenTarget&) = delete;
    OffscreenTarget& operator=(const OffscreenTarget&) = delete;

    // Makes this the draw framebuffer and sets the GL viewport to all of it.
    void bind() const;
    // Back to the window's framebuffer (0).
    static void bindDefault();

    // Resolves the multisampled image into colorTexture().
    void resolve() const;
    // Resolves, then reads RGBA8, top row first (as PNG and ImGui expect).
    std::vector<std::uint8_t> readPixels() const;
    // The resolved colour (GL_RGBA8, bottom row first as GL stores it: show it in
    // ImGui with uv0 = (0, 1), uv1 = (1, 0)). Valid after resolve() or readPixels().
    GLuint colorTexture() const { return m_resolveColor; }

    glm::ivec2 size() const { return m_size; }
    int samples() const { return m_samples; }

private:
    OffscreenTarget() = default;
    void release();

    glm::ivec2 m_size{0};
    int m_samples = 0;
    GLuint m_drawFramebuffer = 0; // multisampled when m_samples > 1, else the resolve one
    GLuint m_drawColor = 0;       // renderbuffer (multisampled only)
    GLuint m_drawDepth = 0;       // renderbuffer
    GLuint m_resolveFramebuffer = 0;
    GLuint m_resolveColor = 0; // texture
};

} // namespace platefit
