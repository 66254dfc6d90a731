// Loads the OpenGL 3.3 core functions through an injected loader, so the same
// renderer runs under GLFW (glfwGetProcAddress) and OSMesa (OSMesaGetProcAddress).
#pragma once

#include <glad/gl.h>

#include "core/expected.h"

namespace platefit {

// Call once a context is current. Fails with a message when the loader gives
// nothing or the context is older than OpenGL 3.3.
Status loadGl(GLADloadfunc getProc);

} // namespace platefit
