// Loads the OpenGL functions through the loader the caller injects.
#include "render/gl_loader.h"

#include <dlfcn.h>
#include <link.h>

#include <string>
#include <vector>

namespace platefit {

namespace {

// Mesa's drivers are the libraries it loads from a "dri" folder (swrast_dri.so
// for llvmpipe).
bool isGlDriver(const std::string& path)
{
    return path.find("/dri/") != std::string::npos && path.ends_with("_dri.so");
}

// Mesa unloads its driver when a display is closed (eglTerminate, XCloseDisplay),
// and loads it again for the next one. Kept loaded instead: a second context
// (another report picture) does not pay for loading it again, and
// LeakSanitizer can name the driver as the owner of the memory it keeps for the
// life of the process; from an unloaded library it is "<unknown module>", which
// no suppression can name.
void keepGlDriversLoaded()
{
    std::vector<std::string> drivers;
    dl_iterate_phdr(
        [](dl_phdr_info* info, std::size_t, void* found) {
            if (info->dlpi_name != nullptr && isGlDriver(info->dlpi_name)) {
                static_cast<std::vector<std::string>*>(found)->emplace_back(info->dlpi_name);
            }
            return 0;
        },
        &drivers);
    // Outside dl_iterate_phdr, which holds the loader's lock.
    for (const std::string& driver : drivers) {
        dlopen(driver.c_str(), RTLD_LAZY | RTLD_NOLOAD | RTLD_NODELETE); // only marks it; never closed
    }
}

} // namespace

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
    keepGlDriversLoaded();
    return Done{};
}

} // namespace platefit
