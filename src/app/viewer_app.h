// The viewer's window object: owns the GLFW window, the ImGui context, the
// renderer, the plan being edited and the workers. Its methods are split by
// concern: viewer_app.cpp (window, frame loop, files), viewer_scene.cpp (the 3D
// view), viewer_volume.cpp (a CT volume's threshold: VolumeThreshold's glue), viewer_panel.cpp (the
// Controls panel), viewer_fit_panel.cpp (its FIT section), viewer_overlays.cpp (status line, welcome, file
// browser), viewer_input.cpp (mouse and keys in the 3D view), viewer_recovery.cpp (undo, redo, autosave and
// restore), viewer_fractures.cpp (the Fracture tool, plates across a line, the lines drawn over the view).
#pragma once

#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "app/app_state.h"
#include "app/autosave.h"
#include "app/bone_view.h"
#include "app/edit_history.h"
#include "app/file_browser.h"
#include "app/frame_stats.h"
#include "app/implant_worker.h"
#include "app/viewer_options.h"
#include "app/volume_threshold.h"
#include "planning/bone/outer_pick.h"
#include "render/camera.h"
#include "render/gpu_mesh.h"
#include "render/offscreen_target.h"
#include "render/scene_renderer.h"

struct GLFWwindow;
struct GLFWcursor;

namespace platefit {

// A built plate on the GPU with its gaps, and what is drawn with it.
struct PlateMesh {
    std::uint64_t revision = 0;
    GpuMesh mesh;
    std::vector<SpanStrip> spans;
    std::vector<ScrewAxis> screws;
};

class ViewerApp {
public:
    ViewerApp(GLFWwindow* window, std::shared_ptr<const Catalog> catalog,
              std::unique_ptr<SceneRenderer> renderer);
    ~ViewerApp();
    ViewerApp(const ViewerApp&) = delete;
    ViewerApp& operator=(const ViewerApp&) = delete;

    // Applies the command line (mesh, plan, plate, centre, view); false when it failed.
    bool start(const ViewerOptions& options);
    // Runs until the window closes, or options.frames frames; returns the exit code.
    int run(const ViewerOptions& options);

    // A file dropped onto the window (called from GLFW's drop callback).
    void dropped(const std::filesystem::path& path) { m_dropped = path; }
    // A key went down (called from GLFW's key callback): Ctrl shortcuts, Enter, Esc, Backspace, F and Home
    // run next frame.
    void keyPressed(int key, int mods);
    // The left button went down (called from GLFW's mouse button callback), at
    // window coordinates and glfwGetTime seconds: a second press soon after and
    // close to the first is a double-click, however the frames fall between them.
    void leftPressed(glm::vec2 position, double seconds);

private:
    enum class Drag { None, Orbit, Pan, Marker };
    enum class Browse { Open, SavePlan, Export };
    // Everything the 3D view's pixels depend on: when it is unchanged the last
    // image is shown again instead of drawing 100,000 triangles in software.
    struct SceneKey {
        glm::mat4 view{0.0f};
        glm::ivec4 viewport{0};
        std::uint64_t bone = 0;                                  // which upload of the bone mesh (0: none)
        std::vector<std::tuple<int, std::uint64_t, int>> plates; // id, built revision, look
        std::vector<glm::vec3> markers;
        int hovered = -1;
        std::optional<glm::vec3> center;
        bool byGap = false;
        bool operator==(const SceneKey&) const = default;
    };

    // viewer_app.cpp
    // The panel, status line and 3D view rectangles for this framebuffer size.
    void layout(glm::ivec2 framebuffer, glm::ivec2 window);
    void frame(const std::optional<std::filesystem::path>& screenshot, bool interactive);
    void submitJobs();
    void collectResults();
    // A CT volume without a threshold asks for one first.
    Status openAny(const std::filesystem::path& path, std::optional<float> iso = std::nullopt);
    // m_state has a new plan (planFile: the file it was opened from; none for
    // a bone): its mesh shown, the file fields and the autosave follow, the
    // history starts afresh and a newer autosave is offered; frameView also
    // frames the camera on the bone, and on the plan's plates when it has some.
    void planOpened(const std::optional<std::filesystem::path>& planFile, bool frameView = true);
    // The bone's surface changed (a new bone, or the same at a new threshold).
    void boneSurfaceChanged();
    void exportPlates();
    void savePlan();
    void keepPlate();
    void report(const std::string& message, bool error = false);
    // "opened ..." with what the bone's loading noted and a plan's warning (shown as an
    // error); the loading warnings also go to stderr.
    void reportOpened(const std::string& message, const std::string& planWarning = "");
    std::string withLoadingNotes(const std::string& message, const std::string& planWarning = "") const;
    bool withCurrent() const { return m_showPlate; }
    float viewAspect() const
    {
        return static_cast<float>(std::max(1, m_view.z)) / static_cast<float>(std::max(1, m_view.w));
    }

    // viewer_scene.cpp
    Status writeScreenshot(const std::filesystem::path& path, glm::ivec2 size) const;
    void syncPlateMeshes();
    // finalFrame: the frame of a screenshot, drawn at full quality even while spinning.
    void renderScene(bool finalFrame);
    // The scene drawn into an offscreen target only when its key changed; false when
    // there is no offscreen target (then the scene is drawn straight to the window).
    bool renderCachedScene(const SceneContent& content, const SceneKey& key, bool moving);
    void showBoneMesh(std::shared_ptr<const TriMesh> mesh);
    void applyView(StartView view);
    void viewAll();
    // Centres and fits these plates in the view (the orientation stays); false when none is placed.
    bool framePlates(const std::vector<const PlateSlot*>& plates);
    void frameCurrentPlate();

    // viewer_volume.cpp: a CT volume's threshold, chosen and changed with a live preview.
    // Reads the volume and asks for its threshold; the preview is shown meanwhile.
    Status chooseVolumeThreshold(const std::filesystem::path& path);
    void collectSurfaces();
    void applySurface(Bone bone);
    // Forgets an outstanding request and its preview (the shown bone is m_state's again).
    void dropSurfaceRequest();
    void drawVolumeChoice();
    // The choice's Open (Enter): its full surface starts a plan. Cancel (Esc): the work stays as it was.
    void acceptVolumeChoice();
    void cancelVolumeChoice();

    // viewer_panel.cpp and viewer_overlays.cpp
    void drawControls();
    void drawPlateModels();
    void drawPlacement();
    void drawKeptList();
    // viewer_fit_panel.cpp: the current plate's fit and its screws, and the gap colours'
    // legend (drawn over the 3D view's lower-left corner while a plate is coloured by gap).
    void drawFit();
    void drawGapLegend();
    // A dot in the colour of the plate's verdict (a ring while it is not measured).
    void drawVerdictDot(const PlateSlot& slot);
    // The Centre on gap button (and G): one undo step; the status line says when there is no gap.
    void centreOnGap();
    void drawViewButtons();
    void drawThreshold();
    void drawFiles();
    void drawStatusLine();
    void drawWelcome();
    void drawBrowser();
    // The file browser for Open, with the RAS surface checkbox.
    void browseToOpen();
    // Asks before a close, or opening another file, would lose a plan that changed since it was saved.
    void drawQuitPrompt();
    void drawUndoButtons();

    // viewer_fractures.cpp: fracture lines drawn on the bone and plates placed across them.
    // The Fracture tool's rows in PLACEMENT: the toggle, the lines' list, Add parallel plate.
    void drawFractureTool();
    // The lines in red over the 3D view (no depth test: seen through the bone, as markers are).
    void drawFractureLines();
    // An Alt+click on the bone: a point of the line being drawn while the tool is
    // on; otherwise the plate across a line within reach, or placed where clicked.
    void pickPoint(const glm::vec3& point);
    void endFractureLine();     // Enter or a double-click
    void removeFracturePoint(); // Backspace
    void stopDrawingLine();     // the Fracture tool turned off
    void addParallelPlate();

    // viewer_recovery.cpp
    // An edit of the plan as one undo step (see EditHistory::edit).
    template <class Change> void recordEdit(EditKind kind, Change&& change)
    {
        m_history.edit(kind, m_state, EditHistory::Clock::now(), [&](AppState&) { change(); });
    }
    void undo();
    void redo();
    // An undo (back) or a redo; the view shows the plan as it is then.
    void travel(bool back);
    // Once a frame: the autosave timer sees the plan's changes and writes when due.
    void tickAutosave();
    void writeAutosave();
    void autosaveSettled(); // the plan is as on disk: nothing to autosave
    void drawRestorePrompt();
    void restoreAutosave();

    // viewer_input.cpp
    void handleViewInput();
    void handleKeys();
    bool pickMode() const;
    // The first bone under the pixel (the orbit's centre, the zoom's target).
    std::optional<SurfaceHit> pickAt(glm::vec2 pixel) const;
    // The outer surface under the pixel (pickOuterSurface): where a click places
    // or drags; in a gap, at the level of the bone around it. Empty, with the
    // reason, where there is none (or no bone planned on: nothing to say).
    Expected<OuterHit> pickOuterAt(glm::vec2 pixel) const;
    // pickOuterAt for a click: the point, or the reason in red on the status line.
    std::optional<glm::vec3> clickedPoint(glm::vec2 pixel);
    // Indices of the baseline samples drawn as markers: every sample when zoomed
    // in, every n-th (always the centre) when they would crowd each other.
    std::vector<std::size_t> visibleMarkers() const;
    int markerUnder(glm::vec2 pixel) const; // a sample index, -1: none
    std::string mouseHint() const;
    void updateCursor(bool overView);

    GLFWwindow* m_window;
    std::shared_ptr<const Catalog> m_catalog;
    std::unique_ptr<SceneRenderer> m_renderer;
    AppState m_state;
    ImplantWorker m_worker;
    Camera m_camera;
    BoneView m_boneView;
    std::map<int, PlateMesh> m_plateMeshes;
    std::optional<OffscreenTarget> m_viewTarget;   // multisampled: the still scene
    std::optional<OffscreenTarget> m_movingTarget; // single-sampled: while the scene changes
    bool m_viewTargetFailed = false;
    SceneKey m_drawnKey;    // what m_viewTarget holds
    SceneKey m_previousKey; // the scene of the last frame
    int m_samples = 4;
    FrameStats m_stats;
    FrameStats m_cpuStats; // process CPU (all threads, llvmpipe's too): unaffected by a busy machine
    std::string m_screenshotError;

    // The 3D view's rectangle in framebuffer pixels (x, y from the top-left, w, h).
    glm::ivec4 m_view{0};
    float m_pixelScale = 1.0f; // framebuffer pixels per window coordinate

    // Controls
    float m_frameDistance = 100.0f; // camera distance of View all: Zoom 1x
    float m_wheelStep = 5.0f;
    bool m_showPlate = true;
    bool m_colourByGap = true; // plates gold to red by their gap to the bone, or plain gold
    bool m_pickToggle = false;
    bool m_fractureTool = false; // Alt+click adds points to a fracture line
    std::optional<std::size_t> m_selectedFracture;
    float m_parallelOffset = kParallelOffsetMm; // Add parallel plate: how far along the line
    bool m_parallelTowardFirst = false;         // ... and toward which of its ends
    bool m_separateFiles = false;
    bool m_rasSurface = false; // surface files opened are in RAS (--ras, the Open dialog's checkbox)
    std::string m_openPath;
    std::string m_exportPath;
    std::string m_planPath;
    FileBrowser m_browser;
    Browse m_browseFor = Browse::Open;

    // CT volumes: a volume's threshold, chosen with a live preview or changed from the panel.
    VolumeThreshold m_threshold;
    bool m_boneMeshIsPreview = false; // m_boneView shows a surface that is not m_state's bone

    // Closing the window with unsaved plates asks first.
    bool m_askingToQuit = false;
    bool m_quitAnyway = false;

    // Status line
    std::string m_message;
    bool m_messageIsError = false;

    // Mouse
    Drag m_drag = Drag::None;
    int m_dragButton = 0; // the ImGui mouse button holding the drag
    glm::vec2 m_lastMouse{0.0f};
    float m_dragS = 0.0f;
    int m_hoveredMarker = -1;
    GLFWcursor* m_crossCursor = nullptr;
    std::optional<std::filesystem::path> m_dropped;
    std::vector<std::pair<int, int>> m_shortcuts; // shortcut keys (and their modifiers) since the last frame
    struct Press {
        glm::vec2 at{0.0f};
        double seconds = -1e9;
    };
    Press m_lastPress; // the press a next one would make a double-click with
    struct Presses {
        int count = 0;        // left presses since the last frame
        bool doubled = false; // one of them was the second of a double-click
    };
    Presses m_presses;

    // Undo, autosave and restore.
    EditHistory m_history;
    Autosave m_autosave;
    std::uint64_t m_autosaveSeen = 0;                    // the state's edit count the autosave timer has seen
    bool m_wroteAutosave = false;                        // this session wrote the autosave now in its place
    std::optional<std::filesystem::path> m_planFile;     // the plan's file: opened from or last saved to
    std::optional<std::filesystem::path> m_restoreOffer; // an autosave newer than the plan just opened

    // Opening another file with unsaved plates asks first.
    struct PendingOpen {
        std::filesystem::path path;
        std::optional<float> iso;
    };
    std::optional<PendingOpen> m_pendingOpen;
    bool m_openAnyway = false; // the prompt was answered: the next openAny goes ahead
    bool m_discardAutosave =
        false; // Open without saving: the old plan's autosave goes once the new one opens
};

} // namespace platefit
