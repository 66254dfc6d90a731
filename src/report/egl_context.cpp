// Creating the surfaceless EGL context, step by step, each failure named.
#include "report/detail/egl_context.h"

#include <cstring>
#include <string_view>

#include "render/gl_loader.h" // glad's gl.h before EGL's headers

// Without this, eglplatform.h includes Xlib.h, whose macros (Status, None)
// collide with platefit's names; the surfaceless platform needs no X.
#define EGL_NO_X11
#include <EGL/egl.h>
#include <EGL/eglext.h>

namespace platefit {

namespace {

bool hasExtension(const char* extensions, std::string_view name)
{
    for (std::string_view rest = extensions != nullptr ? extensions : ""; !rest.empty();) {
        const std::size_t end = std::min(rest.find(' '), rest.size());
        if (rest.substr(0, end) == name) {
            return true;
        }
        rest.remove_prefix(std::min(end + 1, rest.size()));
    }
    return false;
}

std::string eglErrorName(EGLint code)
{
    switch (code) {
    case EGL_NOT_INITIALIZED: return "EGL_NOT_INITIALIZED";
    case EGL_BAD_ACCESS: return "EGL_BAD_ACCESS";
    case EGL_BAD_ALLOC: return "EGL_BAD_ALLOC";
    case EGL_BAD_ATTRIBUTE: return "EGL_BAD_ATTRIBUTE";
    case EGL_BAD_CONFIG: return "EGL_BAD_CONFIG";
    case EGL_BAD_CONTEXT: return "EGL_BAD_CONTEXT";
    case EGL_BAD_DISPLAY: return "EGL_BAD_DISPLAY";
    case EGL_BAD_MATCH: return "EGL_BAD_MATCH";
    case EGL_BAD_PARAMETER: return "EGL_BAD_PARAMETER";
    default: return "EGL error " + std::to_string(code);
    }
}

Error eglFailure(const std::string& what) { return fail(what + " (" + eglErrorName(eglGetError()) + ")"); }

} // namespace

Expected<std::unique_ptr<EglContext>> EglContext::create()
{
    // Client extensions come from the vendor libraries glvnd found: none found,
    // none listed (the variable __EGL_VENDOR_LIBRARY_FILENAMES can hide them).
    if (!hasExtension(eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS), "EGL_MESA_platform_surfaceless")) {
        return fail("no EGL driver offers Mesa's surfaceless platform (EGL_MESA_platform_surfaceless; "
                    "Debian's libegl-mesa0 does)");
    }
    std::unique_ptr<EglContext> context(new EglContext);
    EGLDisplay display = eglGetPlatformDisplay(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
    if (display == EGL_NO_DISPLAY) {
        return eglFailure("EGL gives no surfaceless display");
    }
    EGLint major = 0;
    EGLint minor = 0;
    if (eglInitialize(display, &major, &minor) == EGL_FALSE) {
        return eglFailure("the surfaceless EGL display cannot be initialized");
    }
    context->m_display = display;
    const char* extensions = eglQueryString(display, EGL_EXTENSIONS);
    if (!hasExtension(extensions, "EGL_KHR_surfaceless_context")) {
        return fail("the EGL display cannot make a context current without a surface "
                    "(EGL_KHR_surfaceless_context)");
    }
    if ((major == 1 && minor < 5) && !hasExtension(extensions, "EGL_KHR_create_context")) {
        return fail("EGL " + std::to_string(major) + "." + std::to_string(minor) +
                    " cannot ask for a core profile context (EGL 1.5 or EGL_KHR_create_context)");
    }
    if (eglBindAPI(EGL_OPENGL_API) == EGL_FALSE) {
        return eglFailure("EGL offers no desktop OpenGL");
    }
    // The picture goes to an OffscreenTarget: the config only has to render
    // desktop GL; pbuffer configs are the ones a surfaceless display lists.
    const EGLint configAttributes[] = {EGL_SURFACE_TYPE, EGL_PBUFFER_BIT, EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT,
                                       EGL_NONE};
    EGLConfig config = nullptr;
    EGLint configs = 0;
    if (eglChooseConfig(display, configAttributes, &config, 1, &configs) == EGL_FALSE || configs < 1) {
        return eglFailure("EGL has no configuration that renders OpenGL");
    }
    const EGLint contextAttributes[] = {EGL_CONTEXT_MAJOR_VERSION,
                                        3,
                                        EGL_CONTEXT_MINOR_VERSION,
                                        3,
                                        EGL_CONTEXT_OPENGL_PROFILE_MASK,
                                        EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
                                        EGL_NONE};
    EGLContext gl = eglCreateContext(display, config, EGL_NO_CONTEXT, contextAttributes);
    if (gl == EGL_NO_CONTEXT) {
        return eglFailure("EGL gives no OpenGL 3.3 core context");
    }
    context->m_context = gl;
    if (eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, gl) == EGL_FALSE) {
        return eglFailure("the OpenGL context cannot be made current without a surface");
    }
    if (Status loaded = loadGl(reinterpret_cast<GLADloadfunc>(eglGetProcAddress)); !loaded) {
        return Error{loaded.error()};
    }
    const GLubyte* renderer = glGetString(GL_RENDERER);
    context->m_renderer = renderer != nullptr ? reinterpret_cast<const char*>(renderer) : "unknown";
    return context;
}

EglContext::~EglContext()
{
    if (m_display == nullptr) {
        return;
    }
    if (m_context != nullptr) {
        eglMakeCurrent(m_display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
        eglDestroyContext(m_display, m_context);
    }
    eglTerminate(m_display);
    eglReleaseThread();
}

} // namespace platefit
