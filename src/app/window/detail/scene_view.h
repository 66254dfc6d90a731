// The 3D view's drawing: the plate meshes on the GPU, the scene drawn into an
// offscreen image only when something in it changed (fast while it moves,
// multisampled once still), and screenshots.
#pragma once

#include <array>
#include <cstdint>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <tuple>
#include <vector>

#include "app/window/detail/fragment_layers.h"
#include "app/window/detail/workbench.h"
#include "render/gpu_mesh.h"
#include "render/offscreen_target.h"
#include "render/scene_renderer.h"

namespace platefit {

// A built plate on the GPU with its gaps, and what is drawn with it.
struct PlateMesh {
    std::uint64_t revision = 0;
    GpuMesh mesh;
    std::vector<SpanStrip> spans;
    std::vector<ScrewAxis> screws;
};

// How the plan is shown this frame (the placement tool's settings and markers).
struct SceneLook {
    bool showPlate = true;   // the current plate is drawn
    bool colourByGap = true; // plates gold to red by their gap to the bone, or plain gold
    bool planShown = true;   // false while a new volume's preview is shown alone
    std::vector<glm::vec3> markers;
    int hoveredMarker = -1;
    // The bone's fragments (the Move fragments tool's): the selected one,
    // tinted; its handle's rings; the mirror plane; the plane the ghost is
    // mirrored across; holdGhost while a fragment is dragged.
    std::shared_ptr<const TriMesh> selectedFragment;
    std::vector<HandleRing> rings;
    int hoveredRing = -1;
    std::optional<MirrorPlane> mirrorPlane;
    std::optional<MirrorPlane> ghostPlane;
    bool holdGhost = false;
    // The cores are busy building a CT's surface: a scene drawn fast (without
    // multisampling) as it changed is kept when it stops changing, rather than
    // drawn again multisampled, until this is false again.
    bool stillLater = false;
};

class SceneView {
public:
    explicit SceneView(std::unique_ptr<SceneRenderer> renderer) : m_renderer(std::move(renderer)) {}

    void setSamples(int samples) { m_samples = samples; }
    const SceneStyle& style() const { return m_renderer->style(); }

    // The GPU meshes follow the plates built (a new plan: forget them all).
    void syncPlates(Workbench& bench);
    void clearPlates() { m_plateMeshes.clear(); }
    // Draws the scene; finalFrame: the frame of a screenshot, drawn at full
    // quality even while spinning. True when plates are drawn coloured by gap
    // (their legend is due).
    bool render(Workbench& bench, const SceneLook& look, glm::ivec2 framebuffer, bool finalFrame);

    static Status writeScreenshot(const std::filesystem::path& path, glm::ivec2 size);

private:
    // Everything the 3D view's pixels depend on: when it is unchanged the last
    // image is shown again instead of drawing 100,000 triangles in software.
    struct SceneKey {
        glm::mat4 view{0.0f};
        glm::ivec4 viewport{0};
        std::uint64_t bone = 0;                                  // which upload of the bone mesh (0: none)
        std::vector<std::tuple<int, std::uint64_t, int>> plates; // id, built revision, look
        std::vector<glm::vec3> markers;
        int hovered = -1;
        std::optional<glm::vec3> centre;
        bool byGap = false;
        std::uint64_t fragmentLayers = 0; // which upload of the tint and the ghost
        std::vector<HandleRing> rings;
        int hoveredRing = -1;
        std::optional<std::array<glm::vec3, 4>> mirrorPlane;
        bool operator==(const SceneKey&) const = default;
    };
    // The scene drawn into an offscreen target only when its key changed; false when
    // there is no offscreen target (then the scene is drawn straight to the window).
    bool renderCached(Workbench& bench, const SceneContent& content, const SceneKey& key, bool moving,
                      bool stillLater);

    std::unique_ptr<SceneRenderer> m_renderer;
    std::map<int, PlateMesh> m_plateMeshes;
    FragmentLayers m_fragmentLayers;
    std::optional<OffscreenTarget> m_viewTarget;   // multisampled: the still scene
    std::optional<OffscreenTarget> m_movingTarget; // single-sampled: while the scene changes
    bool m_viewTargetFailed = false;
    SceneKey m_drawnKey;                   // what m_viewTarget holds
    SceneKey m_movingKey;                  // what m_movingTarget holds ...
    const GpuMesh* m_movingBone = nullptr; // ... drawn with this bone mesh (the full one or its proxy)
    SceneKey m_previousKey;                // the scene of the last frame
    int m_samples = 4;
};

} // namespace platefit
