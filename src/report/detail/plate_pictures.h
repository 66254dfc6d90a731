// The report's picture of each plate: the plate on its bone, seen along the
// plate's normal (plate_view.h), drawn by the viewer's SceneRenderer into an
// OffscreenTarget of the GL context that is current (the report's EGL one) and
// read back as RGBA. Create, draw and destroy it with that context current.
#pragma once

#include <cstdint>
#include <memory>
#include <string_view>
#include <vector>

#include <glm/glm.hpp>

#include "core/expected.h"
#include "planning/pipeline/plate_pipeline.h"
#include "render/gpu_mesh.h"
#include "render/offscreen_target.h"
#include "render/scene_renderer.h"

namespace platefit {

struct PictureOptions {
    glm::ivec2 size{800, 600};
    int samples = 4; // multisampling: smooth edges on the thin bars
};

class PlatePictures {
public:
    // Uploads the bone once for every plate's picture.
    static Expected<std::unique_ptr<PlatePictures>> create(const TriMesh& bone,
                                                           const PictureOptions& options = {});

    // RGBA8, top row first, of a plate that was built (its implant and fit).
    Expected<std::vector<std::uint8_t>> draw(const PlateGeometry& plate);

    glm::ivec2 size() const { return m_target.size(); }
    // What the picture shows, as its caption in the report.
    static std::string_view legend();

private:
    PlatePictures(GpuMesh bone, OffscreenTarget target, std::unique_ptr<SceneRenderer> renderer);

    GpuMesh m_bone;
    OffscreenTarget m_target;
    std::unique_ptr<SceneRenderer> m_renderer;
};

// What the picture of one plate holds. The one place its look is chosen: the
// plate's colouring by gap (and spans, screw axes) is switched on here.
SceneContent plateScene(const GpuMesh& bone, const GpuMesh& plate, const PlateGeometry& geometry);

} // namespace platefit
