// How the scene's meshes are shaded and drawn, shared by the files that draw
// them (scene_renderer.cpp, scene_fragments.cpp); not for other rooms.
#pragma once

#include "render/detail/shader_program.h"
#include "render/gpu_mesh.h"
#include "render/scene_renderer.h"

namespace platefit {

struct Material {
    glm::vec3 color{1.0f};
    float ambient = 0.3f;
    float specular = 0.0f;
    float shininess = 16.0f;
    float metallic = 0.0f;
    glm::vec3 emissive{0.0f};
    glm::vec3 rim{0.0f};
};

inline Material boneMaterial(const SceneStyle& style)
{
    // Matte: a faint white sheen only where the bone faces the eye.
    return {style.bone, 0.28f, 0.07f, 24.0f, 0.0f, {}, {}};
}

// Back faces of a closed outward shell are never seen from outside; an open
// mesh shows its inside, lit as its outside (two-sided lighting).
inline void drawMesh(const GpuMesh& mesh)
{
    if (mesh.closedOutward()) {
        glEnable(GL_CULL_FACE);
    } else {
        glDisable(GL_CULL_FACE);
    }
    mesh.draw();
}

inline void applyMaterial(const ShaderProgram& program, const Material& material)
{
    program.set("uColor", material.color);
    program.set("uAmbient", material.ambient);
    program.set("uSpecular", material.specular);
    program.set("uShininess", material.shininess);
    program.set("uMetallic", material.metallic);
    program.set("uEmissive", material.emissive);
    program.set("uRim", material.rim);
}

} // namespace platefit
