// A CT volume's bone threshold in the viewer. A volume opened without one is
// read once and waits here while the user chooses, the surface at the slider's
// value previewed (every second voxel, then full resolution, on the surface
// worker); later the panel's slider rebuilds the bone's surface the same way.
// This owns the worker, the choice and both threshold fields, and says what
// finished; the viewer shows it and opens or replaces the bone.
#pragma once

#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <vector>

#include <glm/glm.hpp>

#include "app/model/volume_surfaces.h"
#include "planning/bone/bone.h"

namespace platefit {

class VolumeThreshold {
public:
    // finished wakes the window when a surface is ready (called on the worker's thread).
    explicit VolumeThreshold(std::function<void()> finished) : m_surfaces(std::move(finished)) {}

    struct Choice {
        std::filesystem::path path;
        BoneVolume volume;
        std::optional<Bone> ready; // the full surface at the chosen threshold, once built
    };

    // A volume just read: its threshold is chosen, starting from the suggested value.
    void choose(const std::filesystem::path& path, BoneVolume volume);
    // The bone's surface at a new threshold, its scale, step and pieces kept (its plates stay).
    void change(const Bone& bone, float iso);
    // Forgets the choice and whatever the worker would still produce.
    void drop();

    const std::optional<Choice>& choice() const { return m_choice; }
    // True when the surfaces on their way open a new plan (a choice), false
    // when they replace the bone's surface.
    bool forNewBone() const { return m_forNewBone; }

    struct Update {
        enum class Kind {
            Preview, // the step-2 surface: to show
            Full,    // the full surface's mesh: to show while its BVH is built
            Chosen,  // a choice's bone: its surface is shown; it opens on Open
            Ready,   // a bone to open (a new plan) or to replace the bone's
        };
        Kind kind = Kind::Preview;
        Status status = Done{};              // an error names the file and the threshold
        std::shared_ptr<const TriMesh> mesh; // Preview's and Full's
        std::optional<Bone> bone;            // Chosen's and Ready's
    };
    // What the worker finished since the last call, in order.
    std::vector<Update> poll();

    // The choice's Open: its full surface when it is built. When it is not,
    // the choice ends and the surface comes as Ready once built.
    std::optional<Bone> accept();

    enum class Action { None, Open, Cancel };
    // The choice's window, its top centred at topCentre (ImGui coordinates);
    // a new slider value asks for its surfaces at once.
    Action drawChoice(glm::vec2 topCentre, bool previewShown);
    // The panel's slider for a bone made from a volume; a new value asks for
    // its surface (see change).
    void drawBoneSlider(const Bone& bone);
    // The panel's field follows the bone as it is now.
    void boneShown(const Bone& bone);

    // The threshold whose full surface is still to come.
    std::optional<float> pendingIso() const { return m_surfaces.pendingIso(); }
    // How far the surface on its way is, when one is.
    std::optional<TaskProgress::Reading> progress() const { return m_surfaces.progress(); }
    bool busy() const { return m_surfaces.busy(); }
    void waitIdle() { m_surfaces.waitIdle(); }
    // What poll gave is drawn: the surface's next stage may start.
    void shown() { m_surfaces.shown(); }

private:
    VolumeSurfaces m_surfaces;
    std::optional<Choice> m_choice;
    bool m_forNewBone = false;
    float m_choiceIso = 0.0f; // the choice window's slider
    float m_boneIso = 0.0f;   // the panel's slider
};

} // namespace platefit
