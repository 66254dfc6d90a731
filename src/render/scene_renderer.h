// Draws the viewer's scene into the current framebuffer: the bone, plates,
// baseline markers, the plate centre and the orientation inset. OpenGL 3.3 core;
// no window, no UI. Create, render and destroy with the context current.
#pragma once

#include <memory>
#include <optional>
#include <vector>

#include <glm/glm.hpp>

#include "geometry/expected.h"
#include "render/camera.h"
#include "render/gpu_mesh.h"

namespace platefit {

enum class PlateLook { Current, Kept, Selected };

struct PlateDrawItem {
    const GpuMesh* mesh = nullptr;
    PlateLook look = PlateLook::Current;
};

struct SceneContent {
    const GpuMesh* bone = nullptr;
    std::vector<PlateDrawItem> plates;
    std::vector<glm::vec3> markers;  // baseline markers, drawn over the bone
    int hoveredMarker = -1;          // index into markers, -1: none
    std::optional<glm::vec3> center; // the current plate's centre
    bool showInset = true;
};

// Colours are RGB in [0, 1] as written to the framebuffer (no sRGB conversion);
// sizes are in framebuffer pixels.
struct SceneStyle {
    glm::vec3 background{0.16f, 0.18f, 0.21f};
    glm::vec3 bone{0.92f, 0.88f, 0.78f};
    glm::vec3 plateCurrent{0.96f, 0.74f, 0.22f};
    glm::vec3 plateKept{0.70f, 0.54f, 0.26f};
    glm::vec3 plateSelectedGlow{0.45f, 0.30f, 0.05f}; // added to the kept colour
    glm::vec3 marker{0.15f, 0.85f, 0.25f};
    glm::vec3 markerHovered{0.65f, 1.0f, 0.35f};
    glm::vec3 center{0.95f, 0.20f, 0.15f};
    float markerDiameter = 9.0f; // shrinks (to 4) where markers crowd, so they read as a dotted line
    float hoveredMarkerDiameter = 15.0f;
    float centerDiameter = 13.0f;
    int insetSize = 110; // side of the square inset in the lower-right corner
};

class SceneRenderer {
public:
    // Compiles the embedded shaders; fails with the compiler's log.
    static Expected<std::unique_ptr<SceneRenderer>> create(const SceneStyle& style = {});
    ~SceneRenderer();
    SceneRenderer(const SceneRenderer&) = delete;
    SceneRenderer& operator=(const SceneRenderer&) = delete;

    // viewport = the 3D view's rectangle (x, y, width, height) in framebuffer
    // pixels measured from the framebuffer's top-left corner (as the UI measures
    // it); only that rectangle is cleared and drawn. Camera pixels are relative
    // to its top-left corner.
    void render(const SceneContent& content, const Camera& camera, glm::ivec2 framebufferSize,
                glm::ivec4 viewport);

    const SceneStyle& style() const { return m_style; }
    void setStyle(const SceneStyle& style) { m_style = style; }

    struct Programs;

private:
    SceneRenderer(const SceneStyle& style, std::unique_ptr<Programs> programs);
    void drawMarkers(const SceneContent& content, const Camera& camera, const glm::mat4& view,
                     const glm::mat4& projection, glm::ivec2 viewSize);
    void drawInset(const Camera& camera, glm::ivec4 glViewportRect);

    SceneStyle m_style;
    std::unique_ptr<Programs> m_programs;
};

} // namespace platefit
