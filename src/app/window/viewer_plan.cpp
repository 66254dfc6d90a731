// What replaces the plan under every tool: opening a file (a surface file
// loaded on a worker, the plan kept until it is ready), restoring an autosave,
// undo and redo. Files are opened here so a bad one only ever produces a
// message, and the plan open stays.
#include <new>
#include <string>
#include <utility>

#include <imgui.h>

#include "app/model/autosave.h"
#include "app/window/detail/viewer_app.h"
#include "app/window/viewer_options.h"
#include "core/file_io.h"

namespace platefit {

Status ViewerApp::openAny(const std::filesystem::path& path, std::optional<float> iso, bool askFirst)
{
    AppState& state = m_bench.state;
    if (askFirst && state.hasUnsavedChanges()) {
        m_files.askBeforeOpen(OpenRequest{path, iso}); // its prompt asks, then opens it or not
        return Done{};
    }
    const auto open = [&]() -> Status {
        dropSurfaceRequest(); // whatever is opened now supersedes a surface still being built
        m_meshes.drop();      // and a mesh still being loaded
        m_startView.reset();
        if (isVolumePath(path) && !iso) {
            return chooseVolumeThreshold(path);
        }
        Status status = Done{};
        if (isPlanFile(path)) {
            std::string warning;
            status = state.openPlan(path, std::nullopt, &warning);
            if (status) {
                planOpened(path);
                m_bench.reportOpened("opened plan " + path.filename().string(), warning);
            }
            return status;
        }
        if (isVolumePath(path)) {
            status = state.openBone(path, iso);
            if (status) {
                planOpened(std::nullopt);
                m_bench.reportOpened("opened " + path.filename().string());
            }
            return status;
        }
        // A surface file loads on the worker (collectMesh); the plan stays until it is ready.
        m_meshes.start(SurfaceSource{path, 1.0f, iso, 1, false,
                                     m_files.rasSurface() ? SurfaceSpace::Ras : SurfaceSpace::Lps});
        m_editsAtMeshStart = state.editCount();
        return Done{};
    };
    // A file too large for the memory there is fails like any bad file: the
    // state changes only once a file is read whole, so the open plan stays.
    try {
        return open();
    } catch (const std::bad_alloc&) {
        return fail("not enough memory to open " + quotedPath(path));
    }
}

Status ViewerApp::collectMesh()
{
    std::optional<Expected<Bone>> loaded = m_meshes.poll();
    if (!loaded) {
        return Done{};
    }
    if (!*loaded) {
        return Error{loaded->error()};
    }
    AppState& state = m_bench.state;
    const std::filesystem::path path = (*loaded)->source.path;
    if (state.editCount() != m_editsAtMeshStart && state.hasUnsavedChanges()) {
        m_files.askBeforeOpen(OpenRequest{path, std::nullopt}); // its answer opens the file again, or not
        return Done{};
    }
    state.openBone(std::move(**loaded));
    planOpened(std::nullopt);
    if (m_startView) {
        m_bench.applyView(*std::exchange(m_startView, std::nullopt));
    }
    m_bench.reportOpened("opened " + path.filename().string());
    return Done{};
}

void ViewerApp::boneSurfaceChanged()
{
    m_bench.showBoneMesh(m_bench.state.bone().surface->sharedMesh());
    m_bench.boneMeshIsPreview = false;
    m_threshold.boneShown(m_bench.state.bone());
}

void ViewerApp::planOpened(const std::optional<std::filesystem::path>& planFile, bool frameView)
{
    boneSurfaceChanged();
    m_scene.clearPlates();
    m_fragmentTool.setOn(false); // another bone: its fragments are others
    m_fragmentTool.select(std::nullopt);
    const std::filesystem::path plan = m_files.planOpened(planFile);
    if (frameView) {
        m_bench.applyView(StartView::Anterior);
        m_bench.view.framePlates(m_bench.state.placedPlates());
    }
    m_bench.history.clear();
    m_recovery.planOpened(plan, m_files.takeDiscardAutosave());
}

void ViewerApp::restoreAutosave(const std::filesystem::path& autosave)
{
    m_meshes.drop(); // the restored plan supersedes a mesh still being loaded
    const std::optional<std::filesystem::path> planFile =
        m_files.planFile(); // the plan's own file stays its file
    std::string warning;
    if (Status s = m_bench.state.openPlan(autosave, std::nullopt, &warning); !s) {
        m_bench.report(s.error(), true);
        return;
    }
    planOpened(planFile);
    m_recovery.restored();
    m_bench.reportOpened("restored the autosave " + autosave.filename().string(), warning);
}

void ViewerApp::travel(bool back)
{
    if (m_threshold.choice()) {
        m_bench.report("open or cancel the new volume first", true); // the plan is not shown meanwhile
        return;
    }
    EditHistory& history = m_bench.history;
    AppState& state = m_bench.state;
    history.end(state); // a drag still going on is a step to undo
    m_placement.stopDragging();
    m_fragmentTool.stopDragging();
    const std::optional<EditKind> kind = back ? history.nextUndo() : history.nextRedo();
    if (!kind) {
        m_bench.report(back ? "nothing to undo" : "nothing to redo");
        return;
    }
    const auto shown = state.bone().surface;
    m_threshold.drop(); // a surface still on its way at another threshold would undo the undo
    if (back) {
        history.undo(state);
    } else {
        history.redo(state);
    }
    // The bone of another threshold comes back as it was kept: shown again, not rebuilt.
    if (state.bone().surface != shown || m_bench.boneMeshIsPreview) {
        boneSurfaceChanged();
    }
    m_bench.report(std::string(back ? "undid " : "redid ") + editName(*kind));
}

void ViewerApp::drawUndoButtons()
{
    const ImGuiStyle& style = ImGui::GetStyle();
    const float width = ImGui::CalcTextSize("Undo").x + ImGui::CalcTextSize("Redo").x +
                        4.0f * style.FramePadding.x + style.ItemSpacing.x;
    ImGui::SameLine(ImGui::GetWindowContentRegionMax().x - width);
    const bool choosing = m_threshold.choice().has_value();
    auto button = [&](const char* label, std::optional<EditKind> next, KeyCommand command) {
        const std::string keys = keyNames(command);
        ImGui::BeginDisabled(!next || choosing);
        const bool pressed = ImGui::SmallButton(label);
        if (ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled)) {
            if (next) {
                ImGui::SetTooltip("%s %s (%s)", label, editName(*next), keys.c_str());
            } else {
                ImGui::SetTooltip("Nothing to %s (%s)", label[0] == 'U' ? "undo" : "redo", keys.c_str());
            }
        }
        ImGui::EndDisabled();
        return pressed;
    };
    if (button("Undo", m_bench.history.nextUndo(), KeyCommand::Undo)) {
        travel(true);
    }
    ImGui::SameLine();
    if (button("Redo", m_bench.history.nextRedo(), KeyCommand::Redo)) {
        travel(false);
    }
}

} // namespace platefit
