// The window and its frame loop: poll events, collect the worker's plates, draw
// the controls, hand the keys and the mouse to the tools, draw the scene.
#include "app/window/detail/viewer_app.h"

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <ctime>

#include <GLFW/glfw3.h>
#include <imgui.h>
#include <imgui_impl_glfw.h>
#include <imgui_impl_opengl3.h>

#include "app/window/detail/sample_volume.h"
#include "app/window/detail/ui_colours.h"
#include "core/version.h"

namespace platefit {

ViewerApp::ViewerApp(GLFWwindow* window, std::shared_ptr<const Catalog> catalog,
                     std::unique_ptr<SceneRenderer> renderer)
    : m_window(window), m_bench(std::move(catalog)), m_worker(buildPlateJob), m_scene(std::move(renderer)),
      m_threshold([] { glfwPostEmptyEvent(); }), // a surface ready: the next frame now, not at the timeout
      m_meshes(loadMeshJob, [] { glfwPostEmptyEvent(); }),
      m_recovery(m_bench, stateFolder(std::getenv("XDG_STATE_HOME"), std::getenv("HOME"))),
      m_navigation(m_bench), m_placement(m_bench, m_recovery), m_fracture(m_bench, m_recovery),
      m_fragmentTool(m_bench), m_fragments(m_bench, m_fragmentTool), m_fit(m_bench),
      m_files(
          m_bench, m_recovery,
          [this](const OpenRequest& request, bool askFirst) {
              if (Status s = openAny(request.path, request.iso, askFirst); !s) {
                  m_bench.report(s.error(), true);
              }
          },
          [] { glfwPostEmptyEvent(); })
{
}

bool ViewerApp::start(const ViewerOptions& options)
{
    glm::ivec2 framebuffer, window;
    glfwGetFramebufferSize(m_window, &framebuffer.x, &framebuffer.y);
    glfwGetWindowSize(m_window, &window.x, &window.y);
    m_bench.view.layout(framebuffer, window);
    m_scene.setSamples(options.samples);
    m_files.setRasSurface(options.space == SurfaceSpace::Ras);
    AppState& state = m_bench.state;
    bool ok = true;
    auto failed = [&](const std::string& message) {
        m_bench.report(message, true);
        ok = false;
    };
    if (options.plan) {
        std::string warning;
        if (Status s = state.openPlan(*options.plan, options.mesh, &warning); !s) {
            failed(s.error());
        } else {
            planOpened(*options.plan);
            m_bench.reportOpened("opened plan " + options.plan->filename().string(), warning);
        }
    } else if (options.mesh) {
        if (Status s = openAny(*options.mesh, options.iso); !s) {
            failed(s.error());
        } else if (options.centre || options.frames > 0) {
            // A run by script: the plate to place needs the bone, and its exit says whether it opened.
            m_meshes.waitIdle();
            if (Status loaded = collectMesh(); !loaded) {
                failed(loaded.error());
            }
        }
    } else if (const auto sample = findSampleVolume()) {
        // The bundled sample skull (a CT volume; bone at 2.9) so there is something to try at once.
        if (Status s = openAny(*sample, 2.9f); !s) {
            m_bench.report(s.error(), true);
        } else {
            m_bench.report(withLoadingNotes(state.bone(), "sample skull (CT at 2.9)"));
        }
    }
    if (!options.plate.empty()) {
        if (m_bench.catalog->find(options.plate) == nullptr) {
            failed("unknown plate '" + options.plate + "' (see platefit plates)");
        } else {
            state.setArticle(options.plate);
        }
    }
    if (options.centre && ok) {
        if (Status s = state.placeAt(*options.centre); !s) {
            failed(s.error());
        } else if (options.angle) {
            state.setAngle(*options.angle);
        }
    }
    m_bench.applyView(options.view);
    if (m_meshes.outstanding()) {
        m_startView = options.view; // the command line's view, once its mesh has loaded
    }
    if (options.plan) {
        m_bench.view.framePlates(state.placedPlates()); // from the direction asked for
    }
    return ok || options.frames == 0; // interactively the message is enough
}

int ViewerApp::run(const ViewerOptions& options)
{
    using Clock = std::chrono::steady_clock;
    for (int n = 0; !glfwWindowShouldClose(m_window); ++n) {
        bool last = options.frames > 0 && n + 1 == options.frames;
        if (last) {
            // The final frame (and its screenshot) shows every plate built.
            m_threshold.waitIdle();
            collectSurfaces();
            m_meshes.waitIdle();
            if (Status s = collectMesh(); !s) {
                m_bench.report(s.error(), true);
            }
            m_files.finishExport();
            m_bench.boneView.waitIdle();
            submitJobs();
            m_worker.waitIdle();
        }
        if (options.spin != 0.0f) {
            m_bench.view.camera().rotateY(options.spin);
        }
        auto begin = Clock::now();
        std::clock_t cpuBegin = std::clock();
        frame(last ? options.screenshot : std::nullopt, options.frames == 0);
        m_frameTimes.add(std::chrono::duration<double, std::milli>(Clock::now() - begin).count());
        m_cpuTimes.add(1000.0 * static_cast<double>(std::clock() - cpuBegin) / CLOCKS_PER_SEC);
        if (last) {
            break;
        }
    }
    if (options.frames == 0) {
        m_recovery.closing();
    }
    if (options.frames > 0) {
        std::printf("frame time %s\ncpu time   %s\n", m_frameTimes.summary().c_str(),
                    m_cpuTimes.summary().c_str());
        if (std::string timeline = m_timeline.summary(); !timeline.empty()) {
            std::printf("CT volume: %s\n", timeline.c_str());
        }
    }
    return m_screenshotError.empty() ? 0 : 1;
}

void ViewerApp::frame(const std::optional<std::filesystem::path>& screenshot, bool interactive)
{
    if (interactive && !m_worker.busy() && !m_threshold.busy() && !m_bench.boneView.preparing()) {
        glfwWaitEventsTimeout(0.1); // nothing moves by itself: sleep until the user acts
    } else if (m_threshold.busy()) {
        // A CT's surface is being built on every core; a frame drawn in software
        // takes its share of them. Until the user acts, frames only show its progress.
        glfwWaitEventsTimeout(0.5);
    } else {
        glfwPollEvents();
    }
    if (interactive && glfwWindowShouldClose(m_window) && !m_files.quitAnswered() &&
        m_bench.state.hasUnsavedChanges()) {
        glfwSetWindowShouldClose(m_window, GLFW_FALSE);
        m_files.askBeforeQuit();
    }
    if (auto dropped = m_events.takeDropped()) {
        if (Status s = openAny(*dropped); !s) {
            m_bench.report(s.error(), true);
        }
    }
    collectResults();
    collectSurfaces();
    if (Status s = collectMesh(); !s) {
        m_bench.report(s.error(), true);
    }
    m_files.collectExport();
    if (Status s = m_bench.boneView.poll(); !s) {
        m_bench.report(s.error(), true);
    }

    glm::ivec2 framebuffer, window;
    glfwGetFramebufferSize(m_window, &framebuffer.x, &framebuffer.y);
    glfwGetWindowSize(m_window, &window.x, &window.y);
    m_bench.view.layout(framebuffer, window);

    ImGui_ImplOpenGL3_NewFrame();
    ImGui_ImplGlfw_NewFrame();
    ImGui::NewFrame();
    drawControls();
    if (m_bench.status.draw(m_bench.view, m_bench.state, shownStatus())) {
        cancelSurface();
    }
    if (!m_bench.state.hasBone() && !m_threshold.choice() && !m_meshes.outstanding()) {
        m_files.drawWelcome();
    }
    drawVolumeChoice();
    m_files.drawBrowser();
    if (m_files.drawUnsavedPrompt()) {
        glfwSetWindowShouldClose(m_window, GLFW_TRUE);
    }
    if (auto autosave = m_recovery.drawRestorePrompt()) {
        restoreAutosave(*autosave);
    }
    handleKeys();
    handleViewInput(); // after the panel, so a wheel notch turns the baseline drawn this frame
    m_recovery.tick();
    submitJobs();
    m_scene.syncPlates(m_bench);

    // No clear of the whole window: the renderer clears the 3D view and the
    // opaque panel and status line cover the rest (a software renderer pays per pixel).
    renderScene(screenshot.has_value());
    m_fracture.drawLines();
    glViewport(0, 0, framebuffer.x, framebuffer.y);
    ImGui::Render();
    ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
    if (screenshot) {
        if (Status s = SceneView::writeScreenshot(*screenshot, framebuffer); !s) {
            m_screenshotError = s.error();
            m_bench.report(s.error(), true);
        }
    }
    glfwSwapBuffers(m_window);
    m_threshold.shown();
    m_timeline.drawn();
}

StatusLine::Shown ViewerApp::shownStatus() const
{
    StatusLine::Shown shown{mouseHint(), m_threshold.pendingIso(),
                            m_worker.busy() || m_bench.state.building(withCurrent()), m_threshold.progress(), {}};
    if (const std::optional<TaskProgress::Reading> loading = m_meshes.progress()) {
        shown.tasks.push_back({"loading mesh", *loading});
    }
    if (std::optional<StatusLine::Shown::Task> exporting = m_files.exportTask()) {
        shown.tasks.push_back(std::move(*exporting));
    }
    return shown;
}

void ViewerApp::drawControls()
{
    const glm::ivec4& rect = m_bench.view.rect();
    float scale = 1.0f / m_bench.view.pixelScale();
    ImGui::SetNextWindowPos(ImVec2(0, 0));
    ImGui::SetNextWindowSize(ImVec2(rect.x * scale, (rect.y + rect.w) * scale));
    ImGui::Begin("Controls", nullptr,
                 ImGuiWindowFlags_NoTitleBar | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoMove |
                     ImGuiWindowFlags_NoCollapse | ImGuiWindowFlags_NoBringToFrontOnFocus);
    ImGui::TextColored(goldColour, "platefit");
    ImGui::SameLine();
    ImGui::TextDisabled("miniplate planning");
    drawUndoButtons();
    m_placement.drawPlateModels();
    m_fracture.drawToggle(m_placement.drawModeButtons());
    m_placement.drawPlacement();
    m_fracture.drawPanel();
    m_fit.draw();
    m_placement.drawKeptList();
    m_navigation.drawViewButtons();
    drawThreshold();
    m_files.drawFiles();
    // Last, so a bone in pieces moves no button above it.
    m_fragments.draw();
    // About: the version, as `platefit --version` prints it.
    const std::string_view version = platefitVersion();
    ImGui::TextDisabled("platefit %.*s", static_cast<int>(version.size()), version.data());
    ImGui::End();
}

void ViewerApp::renderScene(bool finalFrame)
{
    SceneLook look;
    look.showPlate = m_placement.showPlate();
    look.colourByGap = m_placement.colourByGap();
    // A new volume's preview is shown alone; the plates belong to the bone it may replace.
    look.planShown = !(m_bench.boneMeshIsPreview && m_threshold.forNewBone());
    PlacementTool::Markers markers = m_placement.markers();
    look.markers = std::move(markers.points);
    look.hoveredMarker = markers.hovered;
    if (const FragmentTool::Shape* fragment = m_fragmentTool.shape()) {
        look.selectedFragment = fragment->mesh;
    }
    look.rings = m_fragmentTool.rings();
    look.hoveredRing = m_fragmentTool.hoveredRing();
    look.mirrorPlane = m_fragmentTool.shownPlane();
    look.ghostPlane = m_fragmentTool.ghostPlane();
    look.holdGhost = m_fragmentTool.dragging();
    look.stillLater = m_threshold.busy();
    glm::ivec2 framebuffer;
    glfwGetFramebufferSize(m_window, &framebuffer.x, &framebuffer.y);
    if (m_scene.render(m_bench, look, framebuffer, finalFrame)) {
        m_fit.drawGapLegend(m_scene.style());
    }
}

void ViewerApp::submitJobs()
{
    for (PlateJobTicket& ticket : m_bench.state.takeJobs(withCurrent())) {
        m_worker.submit(ticket.id, ticket.revision, std::move(ticket.job));
    }
}

void ViewerApp::collectResults()
{
    for (auto& done : m_worker.poll()) {
        m_bench.state.acceptResult(done.key, done.revision, std::move(done.result));
    }
}

} // namespace platefit
