// The 3D view: the bone and plate meshes on the GPU, the scene drawn into an
// offscreen image only when something in it changed (fast while it moves,
// multisampled once still), the view presets, framing the plates, and screenshots.
#include <algorithm>
#include <cstdint>
#include <map>
#include <vector>

#include <GLFW/glfw3.h>
#include <imgui.h>

#include "app/viewer_app.h"
#include "render/display_mesh.h"
#include "render/plate_display.h"
#include "render/png_writer.h"

namespace platefit {

Status ViewerApp::writeScreenshot(const std::filesystem::path& path, glm::ivec2 size) const
{
    std::vector<std::uint8_t> pixels(static_cast<std::size_t>(size.x) * size.y * 4);
    glFinish();
    glReadBuffer(GL_BACK);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, size.x, size.y, GL_RGBA, GL_UNSIGNED_BYTE, pixels.data());
    std::size_t row = static_cast<std::size_t>(size.x) * 4;
    for (int y = 0; y < size.y / 2; ++y) { // GL's rows run bottom-up, PNG's top-down
        std::swap_ranges(pixels.begin() + y * row, pixels.begin() + (y + 1) * row,
                         pixels.begin() + (size.y - 1 - y) * row);
    }
    return writePng(path, size.x, size.y, pixels);
}

namespace {

// A plate's shell is closed and outward by construction (the implant builder's
// tests check it); a few thousand triangles, put in vertex-cache order here
// (the vertices stay: the gaps are per vertex), with its fit's guides.
Status uploadPlate(PlateMesh& entry, const PlateGeometry& built, const PlateSpec* plate)
{
    const Implant& implant = *built.implant;
    TriMesh ordered = implant.shell;
    optimizeVertexCache(ordered);
    if (!built.fit) {
        return entry.mesh.upload(ordered, Faces::ClosedOutward);
    }
    const Fit& fit = *built.fit;
    // The strip a little wider than a ring, so it shows beside the rings and bars over it.
    const float ring = plate ? plate->ringOuterDiameter : 5.0f;
    entry.spans = spanStrips(implant, fit, ring + 2.0f);
    entry.screws = screwAxes(implant, fit, plate ? plate->thickness : 1.0f);
    return entry.mesh.upload(ordered, Faces::ClosedOutward, shellVertexGaps(implant, fit));
}

} // namespace

void ViewerApp::syncPlateMeshes()
{
    std::map<int, PlateMesh> meshes;
    for (const PlateSlot* slot : m_state.placedPlates()) {
        if (!slot->implant) {
            continue;
        }
        auto cached = m_plateMeshes.find(slot->id);
        PlateMesh entry;
        if (cached != m_plateMeshes.end() && cached->second.revision == slot->builtRevision) {
            entry = std::move(cached->second);
        } else if (Status s = uploadPlate(entry, *slot->built, m_catalog->find(slot->planned.article)); !s) {
            report(s.error(), true);
            continue;
        }
        entry.revision = slot->builtRevision;
        meshes.emplace(slot->id, std::move(entry));
    }
    m_plateMeshes = std::move(meshes);
}

void ViewerApp::renderScene(bool finalFrame)
{
    SceneContent content;
    SceneKey key;
    key.view = m_camera.view();
    key.viewport = m_view;
    key.bone = m_boneView.version();
    key.byGap = m_colourByGap;
    const std::optional<GapScale> gap =
        m_colourByGap ? std::optional<GapScale>(GapScale{m_catalog->fit().fitsMaxGap}) : std::nullopt;
    // A plate, its spans and its screws; the key knows it by id, built revision and look.
    const auto addPlate = [&](const PlateSlot& slot, PlateLook look) {
        auto mesh = m_plateMeshes.find(slot.id);
        if (mesh == m_plateMeshes.end()) {
            return;
        }
        const PlateMesh& entry = mesh->second;
        content.plates.push_back({&entry.mesh, look, gap});
        content.spans.insert(content.spans.end(), entry.spans.begin(), entry.spans.end());
        content.screws.insert(content.screws.end(), entry.screws.begin(), entry.screws.end());
        key.plates.emplace_back(slot.id, entry.revision, static_cast<int>(look));
    };
    // A new volume's preview is shown alone; the plates belong to the bone it may replace.
    if (m_state.hasBone() && !(m_boneMeshIsPreview && m_threshold.forNewBone())) {
        const auto& kept = m_state.kept();
        for (std::size_t i = 0; i < kept.size(); ++i) {
            addPlate(kept[i], m_state.selected() == i ? PlateLook::Selected : PlateLook::Kept);
        }
        const PlateSlot& current = m_state.current();
        if (current.placed) {
            if (m_showPlate) {
                addPlate(current, PlateLook::Current);
            }
            const auto& samples = current.geometry.baseline.samples;
            for (std::size_t i : visibleMarkers()) {
                if (static_cast<int>(i) == m_hoveredMarker) {
                    content.hoveredMarker = static_cast<int>(content.markers.size());
                }
                content.markers.push_back(samples[i].p);
            }
            content.center = current.geometry.placement.center;
        }
    }
    if (gap && !content.plates.empty()) {
        drawGapLegend();
    }
    key.markers = content.markers;
    key.hovered = content.hoveredMarker;
    key.center = content.center;
    // While the scene changes from frame to frame (orbit, pan, zoom, spin, a
    // dragged marker) a large bone is drawn as its proxy, and without
    // multisampling (which costs llvmpipe about twice the time); the first still
    // frame draws the full bone, multisampled.
    const bool moving = !finalFrame && !(key == m_previousKey);
    m_previousKey = key;
    content.bone = m_boneView.forFrame(moving);
    if (renderCachedScene(content, key, moving)) {
        return;
    }
    glm::ivec2 framebuffer;
    glfwGetFramebufferSize(m_window, &framebuffer.x, &framebuffer.y);
    m_renderer->render(content, m_camera, framebuffer, m_view);
}

bool ViewerApp::renderCachedScene(const SceneContent& content, const SceneKey& key, bool moving)
{
    bool fast = moving && m_samples > 1;
    std::optional<OffscreenTarget>& target = fast ? m_movingTarget : m_viewTarget;
    glm::ivec2 size(m_view.z, m_view.w);
    bool fresh = false;
    if (!m_viewTargetFailed && (!target || target->size() != size)) {
        target.reset();
        auto created = OffscreenTarget::create(size, fast ? 0 : m_samples);
        if (!created) {
            m_viewTargetFailed = true; // draw to the window from now on
            m_viewTarget.reset();
            m_movingTarget.reset();
            report("drawing without an offscreen buffer: " + created.error(), true);
        } else {
            target = std::move(*created);
            fresh = true;
        }
    }
    if (!target) {
        return false;
    }
    if (fast || fresh || !(key == m_drawnKey)) {
        target->bind();
        m_renderer->render(content, m_camera, size, glm::ivec4(0, 0, size));
        target->resolve();
        OffscreenTarget::bindDefault();
        m_drawnKey = moving ? SceneKey{} : key; // a moving image is redrawn once the scene is still
    }
    float scale = 1.0f / m_pixelScale;
    ImVec2 from(m_view.x * scale, m_view.y * scale);
    ImVec2 to((m_view.x + m_view.z) * scale, (m_view.y + m_view.w) * scale);
    auto texture = reinterpret_cast<ImTextureID>(static_cast<std::intptr_t>(target->colorTexture()));
    ImGui::GetBackgroundDrawList()->AddImage(texture, from, to, ImVec2(0, 1), ImVec2(1, 0));
    return true;
}

void ViewerApp::showBoneMesh(std::shared_ptr<const TriMesh> mesh)
{
    if (Status s = m_boneView.show(std::move(mesh)); !s) {
        report(s.error(), true);
    }
}

void ViewerApp::applyView(StartView view)
{
    switch (view) {
    case StartView::All:
    case StartView::Anterior:
    case StartView::Posterior: m_camera.setPreset(ViewPreset::Coronal); break;
    case StartView::Left:
    case StartView::Right: m_camera.setPreset(ViewPreset::Sagittal); break;
    case StartView::Superior:
    case StartView::Inferior: m_camera.setPreset(ViewPreset::Axial); break;
    }
    if (view == StartView::Posterior || view == StartView::Right || view == StartView::Inferior) {
        m_camera.opposite();
    }
    viewAll();
}

void ViewerApp::viewAll()
{
    if (const auto& bounds = m_boneView.bounds()) {
        m_camera.frame(*bounds, viewAspect());
        m_frameDistance = m_camera.distance();
    }
}

bool ViewerApp::framePlates(const std::vector<const PlateSlot*>& plates)
{
    std::optional<Box> box;
    auto add = [&box](const glm::vec3& p) {
        box = box ? Box{glm::min(box->min, p), glm::max(box->max, p)} : Box{p, p};
    };
    for (const PlateSlot* slot : plates) {
        if (!slot->placed) {
            continue;
        }
        for (const BaselineSample& sample : slot->geometry.baseline.samples) {
            add(sample.p);
        }
        if (slot->implant) {
            for (const glm::vec3& p : slot->implant->shell.positions) {
                add(p);
            }
        }
    }
    if (!box) {
        return false;
    }
    // Some bone around it: a plate's fit is judged against what surrounds it.
    const float margin = std::max(10.0f, 0.25f * box->diagonal());
    box->min -= glm::vec3(margin);
    box->max += glm::vec3(margin);
    m_camera.focus(*box, viewAspect());
    return true;
}

void ViewerApp::frameCurrentPlate()
{
    if (!framePlates({&m_state.current()})) {
        report("no plate to frame: Alt+click on the bone to place one");
    }
}

} // namespace platefit
