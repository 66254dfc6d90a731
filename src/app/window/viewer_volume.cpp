// CT volumes in the viewer: the glue between the threshold's choice (its
// worker and window, in VolumeThreshold) and what the viewer shows and plans
// on. Opened without a threshold, a volume is read once and previewed while
// the threshold is chosen; Open starts a plan on its full surface. A bone from
// a volume keeps the volume, so the panel's slider can rebuild its surface
// later: every plate stays and moves onto the new surface (the BONE THRESHOLD
// section).
#include <utility>

#include <imgui.h>

#include "app/window/detail/ui_section.h"
#include "app/window/detail/viewer_app.h"

namespace platefit {

Status ViewerApp::chooseVolumeThreshold(const std::filesystem::path& path)
{
    m_timeline.opened();
    auto volume = readBoneVolume(path);
    if (!volume) {
        return Error{volume.error()};
    }
    m_timeline.read();
    m_threshold.choose(path, std::move(*volume));
    m_bench.report("choose the bone threshold of " + path.filename().string());
    return Done{};
}

void ViewerApp::dropSurfaceRequest()
{
    m_threshold.drop();
    if (m_bench.boneMeshIsPreview) {
        m_bench.boneMeshIsPreview = false;
        if (m_bench.state.hasBone()) {
            m_bench.showBoneMesh(m_bench.state.bone().surface->sharedMesh());
            m_bench.applyView(StartView::Anterior);
        } else {
            m_bench.boneView.clear();
        }
    }
}

void ViewerApp::collectSurfaces()
{
    using Kind = VolumeThreshold::Update::Kind;
    for (VolumeThreshold::Update& update : m_threshold.poll()) {
        if (!update.status) {
            m_bench.report(update.status.error(), true); // e.g. no surface at this threshold: choose another
            continue;
        }
        if (update.kind == Kind::Ready) {
            applySurface(std::move(*update.bone));
            continue;
        }
        if (update.kind == Kind::Chosen) {
            m_timeline.ready();
            continue; // its mesh is shown already (Full)
        }
        // The first surface of a new volume to come, preview or full, frames the camera on it.
        bool frame = m_threshold.forNewBone() && !m_bench.boneMeshIsPreview;
        // The preview is drawn as it is: it is soon replaced. The full mesh is
        // prepared for drawing (vertex cache order, the moving view's proxy) while it is shown.
        m_bench.showBoneMesh(update.mesh,
                             update.kind == Kind::Full ? BoneView::Prepare::Later : BoneView::Prepare::Never,
                             Faces::ClosedOutward); // an isosurface's: closed and outward
        m_bench.boneMeshIsPreview = true;
        m_timeline.shown(update.kind == Kind::Full);
        if (frame) {
            m_bench.applyView(StartView::Anterior);
        }
    }
}

void ViewerApp::applySurface(Bone bone)
{
    m_timeline.ready();
    std::string name = bone.source.path.filename().string();
    std::string iso = bone.source.iso ? thresholdText(*bone.source.iso) : "";
    if (m_threshold.forNewBone()) {
        bool framed = m_bench.boneMeshIsPreview;
        m_bench.state.openBone(std::move(bone));
        planOpened(std::nullopt, !framed);
        m_bench.reportOpened("opened " + name + " at threshold " + iso);
        return;
    }
    m_bench.recordEdit(EditKind::Threshold, [&] { m_bench.state.replaceBone(std::move(bone)); });
    boneSurfaceChanged(); // the plan, its files and the view stay
    std::size_t plates = m_bench.state.placedPlates().size();
    m_bench.report("bone surface at threshold " + iso +
                   (plates == 0 ? std::string()
                                : "; " + std::to_string(plates) +
                                      (plates == 1 ? " plate moved" : " plates moved") + " onto it"));
}

void ViewerApp::drawVolumeChoice()
{
    const glm::ivec4& rect = m_bench.view.rect();
    float scale = 1.0f / m_bench.view.pixelScale();
    glm::vec2 topCentre((rect.x + rect.z * 0.5f) * scale, (rect.y + 16.0f) * scale);
    switch (m_threshold.drawChoice(topCentre, m_bench.boneMeshIsPreview)) {
    case VolumeThreshold::Action::Open: acceptVolumeChoice(); break;
    case VolumeThreshold::Action::Cancel: cancelVolumeChoice(); break;
    case VolumeThreshold::Action::None: break;
    }
}

void ViewerApp::drawThreshold()
{
    const Bone& bone = m_bench.state.bone();
    // While another volume's threshold is being chosen, one surface request at a
    // time: a change here would replace that choice's surfaces.
    if (!m_bench.state.hasBone() || !bone.volume || m_threshold.choice()) {
        return;
    }
    section("BONE THRESHOLD");
    m_threshold.drawBoneSlider(bone);
    ImGui::SameLine();
    ImGui::TextDisabled("plates stay");
}

void ViewerApp::acceptVolumeChoice()
{
    if (std::optional<Bone> ready = m_threshold.accept()) {
        applySurface(std::move(*ready));
    }
}

void ViewerApp::cancelSurface()
{
    if (m_threshold.choice()) {
        cancelVolumeChoice(); // as the threshold window's Cancel
        return;
    }
    dropSurfaceRequest();
    if (m_bench.state.hasBone()) {
        m_threshold.boneShown(m_bench.state.bone()); // the slider back at the bone's threshold
    }
    m_bench.report("the new bone surface was cancelled: the bone stays as it was");
}

void ViewerApp::cancelVolumeChoice()
{
    if (!m_threshold.choice()) {
        return;
    }
    dropSurfaceRequest();
    m_bench.report("");
}

} // namespace platefit
