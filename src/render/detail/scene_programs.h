// The renderer's GL programs and per-frame buffers, shared by the files that
// draw the scene (scene_renderer.cpp, scene_guides.cpp); not for other rooms.
#pragma once

#include "render/detail/shader_program.h"
#include "render/detail/stream_buffer.h"
#include "render/scene_renderer.h"

namespace platefit {

struct SceneRenderer::Programs {
    ShaderProgram mesh;
    ShaderProgram marker;
    ShaderProgram overlay;
    ShaderProgram guide;
    StreamBuffer points{3};
    StreamBuffer inset{2, 4};
    StreamBuffer guides{3, 4};
};

} // namespace platefit
