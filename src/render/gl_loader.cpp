// Loads the OpenGL functions through the loader the caller injects.
#include "render/gl_loader.h"

#include <string>

namespace platefit {

Status loadGl(GLADloadfunc getProc)
{
    if (getProc == nullptr) {
        return fail("cannot load OpenGL: no function loader was given");
    }
    const int version = gladLoadGL(getProc);
    if (version == 0) {
        return fail("cannot load OpenGL: no current context, or the driver offers no functions");
    }
    const int major = GLAD_VERSION_MAJOR(version);
    const int minor = GLAD_VERSION_MINOR(version);
    if (major < 3 || (major == 3 && minor < 3)) {
        return fail("OpenGL 3.3 core is needed, but the context offers only " + std::to_string(major) + "." +
                    std::to_string(minor));
    }
    return Done{};
}

} // namespace platefit
