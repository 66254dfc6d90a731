// CT volumes in the viewer: the glue between the threshold's choice (its
// worker and window, in VolumeThreshold) and what the viewer shows and plans
// on. Opened without a threshold, a volume is read once and previewed while
// the threshold is chosen; Open starts a plan on its full surface. A bone from
// a volume keeps the volume, so the panel's slider can rebuild its surface
// later: every plate stays and moves onto the new surface.
#include <utility>

#include "app/viewer_app.h"

namespace platefit {

Status ViewerApp::chooseVolumeThreshold(const std::filesystem::path& path)
{
    auto volume = readBoneVolume(path);
    if (!volume) {
        return Error{volume.error()};
    }
    m_threshold.choose(path, std::move(*volume));
    report("choose the bone threshold of " + path.filename().string());
    return Done{};
}

void ViewerApp::dropSurfaceRequest()
{
    m_threshold.drop();
    if (m_boneMeshIsPreview) {
        m_boneMeshIsPreview = false;
        if (m_state.hasBone()) {
            showBoneMesh(m_state.bone().surface->sharedMesh());
            applyView(StartView::Anterior);
        } else {
            m_boneView.clear();
        }
    }
}

void ViewerApp::collectSurfaces()
{
    using Kind = VolumeThreshold::Update::Kind;
    for (VolumeThreshold::Update& update : m_threshold.poll()) {
        if (!update.bone) {
            report(update.bone.error(), true); // e.g. no surface at this threshold: choose another
            continue;
        }
        if (update.kind == Kind::Ready) {
            applySurface(std::move(*update.bone));
            continue;
        }
        // The first preview of a new volume frames the camera on it.
        bool frame = update.kind == Kind::Preview && m_threshold.forNewBone() && !m_boneMeshIsPreview;
        showBoneMesh(update.bone->surface->sharedMesh());
        m_boneMeshIsPreview = true;
        if (frame) {
            applyView(StartView::Anterior);
        }
    }
}

void ViewerApp::applySurface(Bone bone)
{
    std::string name = bone.source.path.filename().string();
    std::string iso = bone.source.iso ? thresholdText(*bone.source.iso) : "";
    if (m_threshold.forNewBone()) {
        bool framed = m_boneMeshIsPreview;
        m_state.openBone(std::move(bone));
        planOpened(std::nullopt, !framed);
        reportOpened("opened " + name + " at threshold " + iso);
        return;
    }
    recordEdit(EditKind::Threshold, [&] { m_state.replaceBone(std::move(bone)); });
    boneSurfaceChanged(); // the plan, its files and the view stay
    std::size_t plates = m_state.placedPlates().size();
    report("bone surface at threshold " + iso +
           (plates == 0 ? std::string()
                        : "; " + std::to_string(plates) + (plates == 1 ? " plate moved" : " plates moved") +
                              " onto it"));
}

void ViewerApp::drawVolumeChoice()
{
    float scale = 1.0f / m_pixelScale;
    glm::vec2 topCentre((m_view.x + m_view.z * 0.5f) * scale, (m_view.y + 16.0f) * scale);
    switch (m_threshold.drawChoice(topCentre, m_boneMeshIsPreview)) {
    case VolumeThreshold::Action::Open: acceptVolumeChoice(); break;
    case VolumeThreshold::Action::Cancel: cancelVolumeChoice(); break;
    case VolumeThreshold::Action::None: break;
    }
}

void ViewerApp::acceptVolumeChoice()
{
    if (std::optional<Bone> ready = m_threshold.accept()) {
        applySurface(std::move(*ready));
    }
}

void ViewerApp::cancelVolumeChoice()
{
    if (!m_threshold.choice()) {
        return;
    }
    dropSurfaceRequest();
    report("");
}

} // namespace platefit
