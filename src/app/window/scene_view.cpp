// The 3D view's drawing (see scene_view.h).
#include "app/window/detail/scene_view.h"

#include <algorithm>

#include <imgui.h>

#include "render/display_mesh.h"
#include "render/plate_display.h"
#include "render/png_writer.h"

namespace platefit {

Status SceneView::writeScreenshot(const std::filesystem::path& path, glm::ivec2 size)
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

void SceneView::syncPlates(Workbench& bench)
{
    std::map<int, PlateMesh> meshes;
    for (const PlateSlot* slot : bench.state.placedPlates()) {
        if (!slot->implant) {
            continue;
        }
        auto cached = m_plateMeshes.find(slot->id);
        PlateMesh entry;
        if (cached != m_plateMeshes.end() && cached->second.revision == slot->builtRevision) {
            entry = std::move(cached->second);
        } else if (Status s = uploadPlate(entry, *slot->built, bench.catalog->find(slot->planned.id)); !s) {
            bench.report(s.error(), true);
            continue;
        }
        entry.revision = slot->builtRevision;
        meshes.emplace(slot->id, std::move(entry));
    }
    m_plateMeshes = std::move(meshes);
}

bool SceneView::render(Workbench& bench, const SceneLook& look, glm::ivec2 framebuffer, bool finalFrame)
{
    const AppState& state = bench.state;
    const Camera& camera = bench.view.camera();
    SceneContent content;
    SceneKey key;
    key.view = camera.view();
    key.viewport = bench.view.rect();
    key.bone = bench.boneView.version();
    key.byGap = look.colourByGap;
    const std::optional<GapScale> gap =
        look.colourByGap ? std::optional<GapScale>(GapScale{bench.catalog->fit().fitsMaxGap}) : std::nullopt;
    // A plate, its spans and its screws; the key knows it by id, built revision and look.
    const auto addPlate = [&](const PlateSlot& slot, PlateLook plateLook) {
        auto mesh = m_plateMeshes.find(slot.id);
        if (mesh == m_plateMeshes.end()) {
            return;
        }
        const PlateMesh& entry = mesh->second;
        content.plates.push_back({&entry.mesh, plateLook, gap});
        content.spans.insert(content.spans.end(), entry.spans.begin(), entry.spans.end());
        content.screws.insert(content.screws.end(), entry.screws.begin(), entry.screws.end());
        key.plates.emplace_back(slot.id, entry.revision, static_cast<int>(plateLook));
    };
    if (state.hasBone() && look.planShown) {
        const auto& kept = state.kept();
        for (std::size_t i = 0; i < kept.size(); ++i) {
            addPlate(kept[i], state.selected() == i ? PlateLook::Selected : PlateLook::Kept);
        }
        const PlateSlot& current = state.current();
        if (current.placed) {
            if (look.showPlate) {
                addPlate(current, PlateLook::Current);
            }
            content.markers = look.markers;
            content.hoveredMarker = look.hoveredMarker;
            content.centre = current.geometry.placement.centre;
        }
        if (Status s = m_fragmentLayers.sync(state, look.selectedFragment, look.ghostPlane, look.holdGhost);
            !s) {
            bench.report(s.error(), true);
        }
        content.selectedFragment = m_fragmentLayers.selected();
        content.ghost = m_fragmentLayers.ghost();
        content.rings = look.rings;
        content.hoveredRing = look.hoveredRing;
        if (look.mirrorPlane && bench.boneView.bounds()) {
            content.mirrorPlane = mirrorPlaneQuad(*look.mirrorPlane, *bench.boneView.bounds());
        }
    }
    const bool legend = gap && !content.plates.empty();
    key.markers = content.markers;
    key.hovered = content.hoveredMarker;
    key.centre = content.centre;
    key.fragmentLayers = m_fragmentLayers.version();
    key.rings = content.rings;
    key.hoveredRing = content.hoveredRing;
    key.mirrorPlane = content.mirrorPlane;
    // While the scene changes from frame to frame (orbit, pan, zoom, spin, a
    // dragged marker) a large bone is drawn as its proxy, and without
    // multisampling (which costs llvmpipe about twice the time); the first still
    // frame draws the full bone, multisampled.
    const bool moving = !finalFrame && !(key == m_previousKey);
    m_previousKey = key;
    content.bone = bench.boneView.forFrame(moving);
    if (!renderCached(bench, content, key, moving, look.stillLater)) {
        m_renderer->render(content, camera, framebuffer, bench.view.rect());
    }
    return legend;
}

bool SceneView::renderCached(Workbench& bench, const SceneContent& content, const SceneKey& key, bool moving,
                             bool stillLater)
{
    // Kept only when it shows the scene as it is now, the full bone, not its proxy.
    const bool keptFast =
        !moving && stillLater && m_movingTarget && key == m_movingKey && m_movingBone == content.bone;
    bool fast = (moving || keptFast) && m_samples > 1;
    std::optional<OffscreenTarget>& target = fast ? m_movingTarget : m_viewTarget;
    const glm::ivec4& rect = bench.view.rect();
    glm::ivec2 size = bench.view.size();
    bool fresh = false;
    if (!m_viewTargetFailed && (!target || target->size() != size)) {
        target.reset();
        auto created = OffscreenTarget::create(size, fast ? 0 : m_samples);
        if (!created) {
            m_viewTargetFailed = true; // draw to the window from now on
            m_viewTarget.reset();
            m_movingTarget.reset();
            bench.report("drawing without an offscreen buffer: " + created.error(), true);
        } else {
            target = std::move(*created);
            fresh = true;
        }
    }
    if (!target) {
        return false;
    }
    // A fast image is drawn every frame unless kept; a still one when the scene changed.
    const bool redraw = fast ? !keptFast : !(key == m_drawnKey);
    if (fresh || redraw) {
        target->bind();
        m_renderer->render(content, bench.view.camera(), size, glm::ivec4(0, 0, size));
        target->resolve();
        OffscreenTarget::bindDefault();
        if (fast) {
            m_movingKey = key;
            m_movingBone = content.bone;
        } else {
            m_drawnKey = key;
        }
    }
    float scale = 1.0f / bench.view.pixelScale();
    ImVec2 from(rect.x * scale, rect.y * scale);
    ImVec2 to((rect.x + rect.z) * scale, (rect.y + rect.w) * scale);
    auto texture = reinterpret_cast<ImTextureID>(static_cast<std::intptr_t>(target->colorTexture()));
    ImGui::GetBackgroundDrawList()->AddImage(texture, from, to, ImVec2(0, 1), ImVec2(1, 0));
    return true;
}

} // namespace platefit
