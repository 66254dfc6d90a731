// The threshold of a CT volume: its choice, its window and the panel's slider
// (see volume_threshold.h).
#include "app/window/detail/volume_threshold.h"

#include <cmath>
#include <utility>

#include <imgui.h>

#include "app/window/detail/ui_colours.h"

namespace platefit {

namespace {

// A volume the viewer opens itself: full resolution, the largest piece, no scale.
SurfaceSource volumeSource(const std::filesystem::path& path)
{
    SurfaceSource source;
    source.path = path;
    return source;
}

// A value of the range as a person would write it: float noise near zero is zero.
float roundedValue(float value, const IsoRange& range)
{
    return std::abs(value) < 1e-6f * (range.high - range.low) ? 0.0f : value;
}

} // namespace

void VolumeThreshold::choose(const std::filesystem::path& path, BoneVolume volume)
{
    m_choiceIso = volume.range.suggested;
    m_choice = Choice{path, std::move(volume), std::nullopt};
    m_forNewBone = true;
    m_surfaces.request(m_choice->volume, volumeSource(path), m_choiceIso);
}

void VolumeThreshold::change(const Bone& bone, float iso)
{
    if (!bone.volume) {
        return;
    }
    m_forNewBone = false;
    m_surfaces.request(*bone.volume, bone.source, iso);
}

void VolumeThreshold::drop()
{
    m_surfaces.cancel();
    m_choice.reset();
}

std::vector<VolumeThreshold::Update> VolumeThreshold::poll()
{
    using Stage = VolumeSurfaces::Stage;
    std::vector<Update> updates;
    for (VolumeSurfaces::Update& done : m_surfaces.poll()) {
        Update update{Update::Kind::Preview, std::move(done.status), std::move(done.mesh), std::move(done.bone)};
        if (done.stage == Stage::FullMesh) {
            update.kind = Update::Kind::Full;
        } else if (done.stage == Stage::Full && update.status) {
            if (m_forNewBone && m_choice) {
                m_choice->ready = update.bone; // the threshold is not chosen yet: shown, kept for Open
                update.kind = Update::Kind::Chosen;
            } else {
                update.kind = Update::Kind::Ready;
            }
        }
        updates.push_back(std::move(update));
    }
    return updates;
}

std::optional<Bone> VolumeThreshold::accept()
{
    if (!m_choice) {
        return std::nullopt;
    }
    std::optional<Bone> ready = std::move(m_choice->ready);
    m_choice.reset(); // without a surface yet, it opens as soon as it is built
    return ready;
}

VolumeThreshold::Action VolumeThreshold::drawChoice(glm::vec2 topCentre, bool previewShown)
{
    if (!m_choice) {
        return Action::None;
    }
    ImGui::SetNextWindowPos(ImVec2(topCentre.x, topCentre.y), ImGuiCond_Always, ImVec2(0.5f, 0.0f));
    ImGui::SetNextWindowSize(ImVec2(440, 0));
    ImGui::Begin("CT volume threshold", nullptr,
                 ImGuiWindowFlags_NoCollapse | ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoSavedSettings |
                     ImGuiWindowFlags_NoResize);
    const Choice& choice = *m_choice;
    ImGui::TextWrapped("%s is a CT volume. The bone surface is where its values cross the threshold; "
                       "the view shows it at the value below.",
                       choice.path.filename().string().c_str());
    const IsoRange& range = choice.volume.range;
    ImGui::TextDisabled("values from %.4g to %.4g", roundedValue(range.low, range),
                        roundedValue(range.high, range));
    ImGui::SetNextItemWidth(-1);
    bool changed = ImGui::SliderFloat("##threshold", &m_choiceIso, range.low, range.high, "threshold %.4g");
    ImGui::TextDisabled("Ctrl+click the slider to type a value");
    // CT in Hounsfield units: the presets of the command line's --iso.
    for (auto [label, value] :
         {std::pair{"Bone (300 HU)", boneHu}, std::pair{"Dense bone (700 HU)", denseBoneHu}}) {
        if (value > range.low && value < range.high) {
            ImGui::SameLine();
            if (ImGui::SmallButton(label)) {
                m_choiceIso = value;
                changed = true;
            }
        }
    }
    if (changed) {
        m_choice->ready.reset();
        m_forNewBone = true;
        m_surfaces.request(m_choice->volume, volumeSource(m_choice->path), m_choiceIso);
    }
    if (m_choice->ready) {
        ImGui::TextDisabled("full surface: %zu triangles", m_choice->ready->mesh().triangles.size());
    } else {
        ImGui::TextColored(goldColour, previewShown ? "preview (every 2nd voxel); full surface building..."
                                                    : "building the surface...");
    }
    Action action = Action::None;
    if (ImGui::Button("Open", ImVec2(120, 0))) {
        action = Action::Open;
    }
    ImGui::SameLine();
    if (ImGui::Button("Cancel", ImVec2(120, 0))) {
        action = Action::Cancel;
    }
    ImGui::SameLine();
    ImGui::TextDisabled("Enter / Esc");
    ImGui::End();
    return action;
}

void VolumeThreshold::drawBoneSlider(const Bone& bone)
{
    if (!bone.volume) {
        return;
    }
    const IsoRange& range = bone.volume->range;
    ImGui::SetNextItemWidth(ImGui::GetContentRegionAvail().x * 0.62f);
    if (ImGui::SliderFloat("##bone threshold", &m_boneIso, range.low, range.high, "%.2f")) {
        change(bone, m_boneIso);
    }
    if (ImGui::IsItemHovered()) {
        ImGui::SetTooltip("The CT value where the bone surface is taken (Ctrl+click to type).\n"
                          "The plates stay and move onto the new surface.");
    }
}

void VolumeThreshold::boneShown(const Bone& bone)
{
    if (bone.volume) {
        m_boneIso = bone.source.iso.value_or(bone.volume->range.suggested);
    }
}

} // namespace platefit
