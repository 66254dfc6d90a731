// The viewer's command line: `platefit [MESH | PLAN.json] [--plan PLAN.json]
// [--plate ID] [--center X,Y,Z [--angle DEG]] [--view NAME] [--size WxH]
// [--iso VALUE] [--ras] [--samples N] [--frames N [--spin DEG] [--screenshot OUT.png]]`.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "core/expected.h"
#include "planning/bone/bone.h"

namespace platefit {

// The directions the camera can start from (patient directions: z superior, -y anterior).
enum class StartView { All, Anterior, Posterior, Left, Right, Superior, Inferior };

struct ViewerOptions {
    std::optional<std::filesystem::path> mesh; // a bone surface or CT volume
    std::optional<std::filesystem::path> plan;
    std::string plate; // id (or article) of the current plate; empty: the catalog's first
    std::optional<glm::vec3> centre;
    std::optional<float> angle; // degrees, see directionFromAngle
    StartView view = StartView::All;
    glm::ivec2 size{1280, 800}; // framebuffer size
    int samples = 4;            // multisampling of the 3D view; 0 is much faster in software
    std::optional<float> iso;   // threshold when the mesh is a CT volume ("bone" and "dense-bone" read as HU)
    SurfaceSpace space = SurfaceSpace::Lps; // --ras: the surface file is in RAS
    int frames = 0;                         // 0: run until the window closes
    float spin = 0.0f; // degrees the camera turns each frame (benchmarks every frame redrawn)
    std::optional<std::filesystem::path> screenshot;
    bool help = false;
};

// Names accepted by --view: coronal, sagittal, axial, their opposites and all.
std::optional<StartView> parseStartView(const std::string& name);

// args excludes the program name. A positional *.json is taken as the plan.
Expected<ViewerOptions> parseViewerOptions(const std::vector<std::string>& args);

const char* viewerUsage();

// Whether the file is a plan (by its name, as the file-format table says).
bool isPlanFile(const std::filesystem::path& path);

} // namespace platefit
