// Draws the viewer's scene into the current framebuffer: the bone (its
// selected fragment tinted), plates (plain, or coloured by their gap to the
// bone), the spans they lie over, the axes of their screws, the mirrored bone
// and the mirror plane (translucent), the fragment handle's rings, baseline
// markers, the plate centre and the orientation inset. OpenGL 3.3 core; no
// window, no UI. Create, render and destroy with the context current.
#pragma once

#include <array>
#include <memory>
#include <optional>
#include <vector>

#include <glm/glm.hpp>

#include "core/expected.h"
#include "render/camera.h"
#include "render/fragment_display.h"
#include "render/gpu_mesh.h"
#include "render/plate_display.h"

namespace platefit {

enum class PlateLook { Current, Kept, Selected };

// Colouring a plate by its gap to the bone. Its mesh carries a gap per vertex
// (GpuMesh::upload(shell, faces, shellVertexGaps(implant, fit))): gold
// (SceneStyle::gapTouch) where the gap is 0 or less, shading linearly to red
// (gapFar) at redAtMm and beyond, gapNotMeasured where the fit measured none
// (over a span). A kept plate's colours are dimmed by SceneStyle::keptShade, as
// its plain gold is.
struct GapScale {
    float redAtMm = 1.5f; // the catalog's fits_max_gap_mm (FitThresholds::fitsMaxGap)
};

struct PlateDrawItem {
    const GpuMesh* mesh = nullptr;
    PlateLook look = PlateLook::Current;
    // Coloured by gap when set and the mesh has gaps; otherwise the look's plain colour.
    std::optional<GapScale> gap = std::nullopt;
};

struct SceneContent {
    const GpuMesh* bone = nullptr;
    std::vector<PlateDrawItem> plates;
    std::vector<SpanStrip> spans;    // outlined and hatched where the plates cross no bone (spanStrips)
    std::vector<ScrewAxis> screws;   // drawn through the holes, dimmer where bone hides them (screwAxes)
    std::vector<glm::vec3> markers;  // baseline markers, drawn over the bone
    int hoveredMarker = -1;          // index into markers, -1: none
    std::optional<glm::vec3> centre; // the current plate's centre
    bool showInset = true;
    // The bone's fragments (scene_fragments.cpp).
    const GpuMesh* selectedFragment = nullptr; // its triangles as in the bone: drawn over it, tinted
    const GpuMesh* ghost = nullptr; // the bone's mirror image (outward), translucent, its front faces only
    std::optional<std::array<glm::vec3, 4>> mirrorPlane; // a translucent square (mirrorPlaneQuad)
    std::vector<HandleRing> rings; // the selected fragment's handle, about x, y, z; seen through the bone
    int hoveredRing = -1;          // index into rings, -1: none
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
    glm::vec3 centre{0.95f, 0.20f, 0.15f};
    glm::vec3 gapTouch{0.96f, 0.74f, 0.22f}; // the plate's gold
    glm::vec3 gapFar{0.90f, 0.10f, 0.08f};
    glm::vec3 gapNotMeasured{0.58f, 0.62f, 0.68f}; // titanium grey: over a span
    float keptShade = 0.75f;                       // kept plates' gap colours, times this
    glm::vec3 span{0.10f, 0.88f, 0.92f};
    glm::vec3 screw{0.30f, 0.42f, 1.0f};
    glm::vec3 screwHidden{0.22f, 0.30f, 0.70f}; // the part inside the bone, seen through it
    float spanLineWidth = 2.0f;
    float screwLineWidth = 3.0f;
    float markerDiameter = 9.0f; // shrinks (to 4) where markers crowd, so they read as a dotted line
    float hoveredMarkerDiameter = 15.0f;
    float centreDiameter = 13.0f;
    int insetSize = 110; // side of the square inset in the lower-right corner

    glm::vec3 fragmentSelected{0.66f, 0.80f, 0.95f}; // the bone's colour tinted toward blue
    glm::vec3 ghost{0.55f, 0.85f, 0.80f};
    float ghostOpacity = 0.30f;
    glm::vec3 mirrorPlane{0.30f, 0.65f, 1.0f};
    float mirrorPlaneOpacity = 0.28f;
    std::array<glm::vec3, 3> ringColours{glm::vec3{0.95f, 0.25f, 0.25f}, glm::vec3{0.30f, 0.90f, 0.30f},
                                         glm::vec3{0.35f, 0.50f, 1.0f}}; // about x, y, z
    float ringWidth = 2.5f;
    float hoveredRingWidth = 5.0f;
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
    // Span strips and screw axes (scene_guides.cpp).
    void drawGuides(const SceneContent& content, const Camera& camera, const glm::mat4& view,
                    const glm::mat4& projection, glm::ivec2 viewSize);
    void drawInset(const Camera& camera, glm::ivec4 glViewportRect);
    // The mirrored bone and the mirror plane, blended over what is drawn; then
    // the handle's rings over everything (scene_fragments.cpp).
    void drawTranslucent(const SceneContent& content, const Camera& camera, const glm::mat4& view,
                         const glm::mat4& projection, glm::ivec2 viewSize);
    void drawRings(const SceneContent& content, const Camera& camera, const glm::mat4& view,
                   const glm::mat4& projection, glm::ivec2 viewSize);

    SceneStyle m_style;
    std::unique_ptr<Programs> m_programs;
};

} // namespace platefit
