// The viewer's window object: the frame loop, and the dispatch of the window's
// events to the tools, in a fixed order, each saying whether it took one. The
// tools own their state and draw their own parts:
// - NavigationTool: the camera (orbit, pan, zoom, double-click), the VIEW section;
// - PlacementTool: the current plate (pick, wheel, markers), PLATE MODEL,
//   PLACEMENT and KEPT PLATES;
// - FractureTool: fracture lines and the plates across them;
// - FitPanel: the FIT section and the gap legend;
// - FragmentTool, FragmentPanel: the bone's fragments (Move fragments, the
//   mirror plane and the ghost), the FRAGMENTS section;
// - RecoveryTool: the autosave and the offer to restore it;
// - FileActions: open, save, export (in the background), the browser and the
//   unsaved-plan question;
// - VolumeThreshold: a CT volume's threshold (viewer_volume.cpp is its glue).
// The keys are in one table (key_commands.h). What the tools share (the plan,
// its history, the camera, the status line) is the Workbench; opening a plan,
// undo and redo replace it under every tool, so they are here.
#pragma once

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "app/model/frame_stats.h"
#include "app/model/implant_worker.h"
#include "app/model/mesh_loader.h"
#include "app/model/surface_timeline.h"
#include "app/window/detail/file_actions.h"
#include "app/window/detail/fit_panel.h"
#include "app/window/detail/fracture_tool.h"
#include "app/window/detail/fragment_panel.h"
#include "app/window/detail/fragment_tool.h"
#include "app/window/detail/navigation_tool.h"
#include "app/window/detail/placement_tool.h"
#include "app/window/detail/recovery_tool.h"
#include "app/window/detail/scene_view.h"
#include "app/window/detail/volume_threshold.h"
#include "app/window/detail/window_events.h"
#include "app/window/detail/workbench.h"
#include "app/window/viewer_options.h"

struct GLFWwindow;

namespace platefit {

class ViewerApp {
public:
    ViewerApp(GLFWwindow* window, std::shared_ptr<const Catalog> catalog,
              std::unique_ptr<SceneRenderer> renderer);
    ViewerApp(const ViewerApp&) = delete;
    ViewerApp& operator=(const ViewerApp&) = delete;

    // Applies the command line (mesh, plan, plate, centre, view); false when it failed.
    bool start(const ViewerOptions& options);
    // Runs until the window closes, or options.frames frames; returns the exit code.
    int run(const ViewerOptions& options);

    // GLFW's callbacks (viewer.cpp) queue the window's events here for the next frame.
    WindowEvents& events() { return m_events; }

private:
    // viewer_app.cpp: the frame loop.
    void frame(const std::optional<std::filesystem::path>& screenshot, bool interactive);
    void drawControls();
    // What the status line shows besides its message: the hint and the work going on.
    StatusLine::Shown shownStatus() const;
    void renderScene(bool finalFrame);
    void submitJobs();
    void collectResults();
    bool withCurrent() const { return m_placement.showPlate(); }

    // viewer_plan.cpp: what replaces the plan under every tool.
    // Opens a bone, a CT volume (without a threshold it asks for one first) or
    // a plan; with askFirst, an unsaved plan is asked about first.
    Status openAny(const std::filesystem::path& path, std::optional<float> iso = std::nullopt,
                   bool askFirst = true);
    // The state has a new plan (planFile: the file it was opened from; none for
    // a bone): its mesh shown, the file fields and the autosave follow, the
    // history starts afresh and a newer autosave is offered; frameView also
    // frames the camera on the bone, and on the plan's plates when it has some.
    void planOpened(const std::optional<std::filesystem::path>& planFile, bool frameView = true);
    // A surface file opened on the worker, once it is loaded: its bone starts a
    // new plan, unless the plan open was changed while it loaded and is unsaved
    // (then the unsaved-plan question is asked again). Returns its failure.
    Status collectMesh();
    // The bone's surface changed (a new bone, or the same at a new threshold).
    void boneSurfaceChanged();
    void restoreAutosave(const std::filesystem::path& autosave);
    // An undo (back) or a redo; the view shows the plan as it is then.
    void travel(bool back);
    void drawUndoButtons();

    // viewer_dispatch.cpp: the window's events to the tools.
    void handleKeys();
    void handleViewInput();
    // Alt held or the Pick toggle on; never while a volume's threshold is chosen.
    bool pickMode() const;
    std::string mouseHint() const;

    // viewer_volume.cpp: a CT volume's threshold, chosen and changed with a live preview.
    // Reads the volume and asks for its threshold; the preview is shown meanwhile.
    Status chooseVolumeThreshold(const std::filesystem::path& path);
    void collectSurfaces();
    void applySurface(Bone bone);
    // Forgets an outstanding request and its preview (the shown bone is the state's again).
    void dropSurfaceRequest();
    void drawVolumeChoice();
    void drawThreshold();
    // The choice's Open (Enter): its full surface starts a plan. Cancel (Esc): the work stays as it was.
    void acceptVolumeChoice();
    void cancelVolumeChoice();
    // The status line's Cancel of a surface being built: a choice ends as by its
    // Cancel; a new threshold of the bone is dropped, the bone stays.
    void cancelSurface();

    GLFWwindow* m_window;
    Workbench m_bench;
    ImplantWorker m_worker;
    SceneView m_scene;
    VolumeThreshold m_threshold;
    MeshLoader m_meshes;
    std::uint64_t m_editsAtMeshStart = 0; // the plan's editCount when the loading mesh was asked for
    std::optional<StartView> m_startView; // the command line's view, for its mesh still loading
    RecoveryTool m_recovery;
    NavigationTool m_navigation;
    PlacementTool m_placement;
    FractureTool m_fracture;
    FragmentTool m_fragmentTool;
    FragmentPanel m_fragments;
    FitPanel m_fit;
    FileActions m_files;
    WindowEvents m_events;
    PickCursor m_cursor;
    FrameStats m_frameTimes;
    FrameStats m_cpuTimes; // process CPU (all threads, llvmpipe's too): unaffected by a busy machine
    SurfaceTimeline m_timeline;
    std::string m_screenshotError;
};

} // namespace platefit
