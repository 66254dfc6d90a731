// The report's OpenGL context with no display: EGL on Mesa's surfaceless
// platform (EGL_MESA_platform_surfaceless), an OpenGL 3.3+ core context made
// current without a surface (EGL_KHR_surfaceless_context), its functions loaded
// into the render layer's loader through eglGetProcAddress. The renderer then
// draws into an OffscreenTarget. (The tests' OSMesa stays in the tests.)
#pragma once

#include <memory>
#include <string>

#include "core/expected.h"

namespace platefit {

class EglContext {
public:
    // Fails with a message that says which step failed and what it needs:
    // "no EGL driver offers Mesa's surfaceless platform (EGL_MESA_platform_surfaceless)".
    static Expected<std::unique_ptr<EglContext>> create();
    ~EglContext();
    EglContext(const EglContext&) = delete;
    EglContext& operator=(const EglContext&) = delete;

    // GL_RENDERER: "llvmpipe (LLVM 15.0.6, 256 bits)".
    const std::string& renderer() const { return m_renderer; }

private:
    EglContext() = default;

    // EGLDisplay and EGLContext (both pointers), kept opaque so that no one
    // including this header gets EGL's headers.
    void* m_display = nullptr;
    void* m_context = nullptr;
    std::string m_renderer;
};

} // namespace platefit
