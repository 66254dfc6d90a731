// CT volumes in the viewer. Opened without a threshold, a volume is read once
// and a small window asks for the threshold while the surface at the current
// value is previewed (voxel step 2, then full resolution, both on the surface
// worker); Open starts a plan on it. A bone from a volume keeps the volume, so
// the panel's threshold slider can rebuild its surface later: every plate stays
// and moves onto the new surface.
#include <cmath>
#include <utility>

#include <imgui.h>

#include "app/ui_colours.h"
#include "app/viewer_app.h"

namespace platefit {
namespace {

// A value of the range as a person would write it: float noise near zero is zero.
float roundedValue(float value, const IsoRange& range)
{
    return std::abs(value) < 1e-6f * (range.high - range.low) ? 0.0f : value;
}

// A volume the viewer opens itself: full resolution, the largest piece, no scale.
SurfaceSource volumeSource(const std::filesystem::path& path)
{
    SurfaceSource source;
    source.path = path;
    return source;
}

} // namespace

Status ViewerApp::chooseVolumeThreshold(const std::filesystem::path& path)
{
    auto volume = readVolume(path);
    if (!volume) {
        return fail(volume.error());
    }
    VolumeChoice choice;
    choice.range = isoRange(*volume);
    choice.volume = std::make_shared<const Volume>(std::move(*volume));
    choice.path = path;
    m_volumeIso = choice.range.suggested;
    m_volumeChoice = std::move(choice);
    requestSurface(m_volumeChoice->volume, volumeSource(path), m_volumeIso, true);
    report("choose the bone threshold of " + path.filename().string());
    return Done{};
}

void ViewerApp::requestSurface(std::shared_ptr<const Volume> volume, const SurfaceSource& source, float iso,
                               bool newBone)
{
    m_surfaceForNewBone = newBone;
    if (m_volumeChoice) {
        m_volumeChoice->ready.reset();
    }
    m_surfaces.request(std::move(volume), source, iso);
}

void ViewerApp::dropSurfaceRequest()
{
    m_surfaces.cancel();
    m_volumeChoice.reset();
    if (m_boneMeshIsPreview) {
        m_boneMeshIsPreview = false;
        if (m_state.hasBone()) {
            showBoneMesh(m_state.bone().surface->mesh());
            applyView(StartView::Anterior);
        } else {
            m_boneMesh = GpuMesh();
            ++m_boneMeshVersion;
        }
    }
}

void ViewerApp::collectSurfaces()
{
    for (VolumeSurfaces::Update& update : m_surfaces.poll()) {
        if (!update.bone) {
            report(update.bone.error(), true); // e.g. no surface at this threshold: choose another
            continue;
        }
        if (!update.full) {
            // The first preview of a new volume frames the camera on it.
            bool frame = m_surfaceForNewBone && !m_boneMeshIsPreview;
            showBoneMesh(update.bone->surface->mesh());
            m_boneMeshIsPreview = true;
            if (frame) {
                applyView(StartView::Anterior);
            }
        } else if (m_surfaceForNewBone && m_volumeChoice) {
            showBoneMesh(update.bone->surface->mesh()); // the threshold is not chosen yet
            m_boneMeshIsPreview = true;
            m_volumeChoice->ready = std::move(*update.bone);
        } else {
            applySurface(std::move(*update.bone));
        }
    }
}

void ViewerApp::applySurface(Bone bone)
{
    std::string name = bone.path.filename().string();
    std::string iso = bone.iso;
    if (m_surfaceForNewBone) {
        bool framed = m_boneMeshIsPreview;
        bone.hash = inputHash(bone.path); // read by chooseVolumeThreshold, not by loadBone
        m_state.openBone(std::move(bone));
        boneChanged(!framed);
        reportOpened("opened " + name + " at threshold " + iso);
        return;
    }
    m_state.replaceBone(std::move(bone));
    boneSurfaceChanged(); // the plan, its files and the view stay
    std::size_t plates = m_state.placedPlates().size();
    report("bone surface at threshold " + iso +
           (plates == 0 ? std::string()
                        : "; " + std::to_string(plates) + (plates == 1 ? " plate moved" : " plates moved") +
                              " onto it"));
}

void ViewerApp::drawVolumeChoice()
{
    if (!m_volumeChoice) {
        return;
    }
    float scale = 1.0f / m_pixelScale;
    ImGui::SetNextWindowPos(ImVec2((m_view.x + m_view.z * 0.5f) * scale, (m_view.y + 16.0f) * scale),
                            ImGuiCond_Always, ImVec2(0.5f, 0.0f));
    ImGui::SetNextWindowSize(ImVec2(440, 0));
    ImGui::Begin("CT volume threshold", nullptr,
                 ImGuiWindowFlags_NoCollapse | ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoSavedSettings |
                     ImGuiWindowFlags_NoResize);
    const VolumeChoice& choice = *m_volumeChoice;
    ImGui::TextWrapped("%s is a CT volume. The bone surface is where its values cross the threshold; "
                       "the view shows it at the value below.",
                       choice.path.filename().string().c_str());
    const IsoRange& range = choice.range;
    ImGui::TextDisabled("values from %.4g to %.4g", roundedValue(range.low, range),
                        roundedValue(range.high, range));
    ImGui::SetNextItemWidth(-1);
    bool changed = ImGui::SliderFloat("##threshold", &m_volumeIso, range.low, range.high, "threshold %.4g");
    ImGui::TextDisabled("Ctrl+click the slider to type a value");
    // CT in Hounsfield units: the presets of the command line's --iso.
    for (auto [label, value] :
         {std::pair{"Bone (300 HU)", boneHu}, std::pair{"Dense bone (700 HU)", denseBoneHu}}) {
        if (value > range.low && value < range.high) {
            ImGui::SameLine();
            if (ImGui::SmallButton(label)) {
                m_volumeIso = value;
                changed = true;
            }
        }
    }
    if (changed) {
        requestSurface(choice.volume, volumeSource(choice.path), m_volumeIso, true);
    }
    if (m_volumeChoice->ready) {
        ImGui::TextDisabled("full surface: %zu triangles",
                            m_volumeChoice->ready->surface->mesh().triangles.size());
    } else {
        ImGui::TextColored(goldColour, m_boneMeshIsPreview
                                           ? "preview (every 2nd voxel); full surface building..."
                                           : "building the surface...");
    }
    if (ImGui::Button("Open", ImVec2(120, 0))) {
        acceptVolumeChoice();
    }
    ImGui::SameLine();
    if (ImGui::Button("Cancel", ImVec2(120, 0))) {
        cancelVolumeChoice();
    }
    ImGui::SameLine();
    ImGui::TextDisabled("Enter / Esc");
    ImGui::End();
}

void ViewerApp::acceptVolumeChoice()
{
    if (!m_volumeChoice) {
        return;
    }
    std::optional<Bone> ready = std::move(m_volumeChoice->ready);
    m_volumeChoice.reset(); // without a surface yet, it opens as soon as it is built
    if (ready) {
        applySurface(std::move(*ready));
    }
}

void ViewerApp::cancelVolumeChoice()
{
    if (!m_volumeChoice) {
        return;
    }
    dropSurfaceRequest();
    report("");
}

} // namespace platefit
