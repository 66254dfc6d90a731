// The window and its frame loop: poll events, collect the worker's plates, draw
// the controls, apply the mouse, draw the scene. Files are opened here so a bad
// one only ever produces a message.
#include "app/viewer_app.h"
#include "core/file_io.h"

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <new>

#include <GLFW/glfw3.h>
#include <imgui.h>
#include <imgui_impl_glfw.h>
#include <imgui_impl_opengl3.h>

namespace platefit {

ViewerApp::ViewerApp(GLFWwindow* window, std::shared_ptr<const Catalog> catalog,
                     std::unique_ptr<SceneRenderer> renderer)
    : m_window(window), m_catalog(catalog), m_renderer(std::move(renderer)), m_state(catalog),
      m_worker(buildPlateJob), m_crossCursor(glfwCreateStandardCursor(GLFW_CROSSHAIR_CURSOR)),
      m_autosave(stateFolder(std::getenv("XDG_STATE_HOME"), std::getenv("HOME")))
{
}

ViewerApp::~ViewerApp() { glfwDestroyCursor(m_crossCursor); }

void ViewerApp::report(const std::string& message, bool error)
{
    m_message = message;
    m_messageIsError = error;
    if (error) {
        std::fprintf(stderr, "platefit: %s\n", message.c_str());
    }
}

std::string ViewerApp::withLoadingNotes(const std::string& message, const std::string& planWarning) const
{
    std::vector<std::string> warnings = m_state.bone().report.warnings;
    if (!planWarning.empty()) {
        warnings.insert(warnings.begin(), planWarning);
    }
    std::string text = message;
    for (const std::string& warning : warnings) {
        text += (text == message ? ": " : "; ") + warning;
    }
    return text;
}

void ViewerApp::reportOpened(const std::string& message, const std::string& planWarning)
{
    for (const std::string& warning : m_state.bone().report.warnings) {
        std::fprintf(stderr, "platefit: warning: %s\n", warning.c_str()); // once, when it is opened
    }
    report(withLoadingNotes(message, planWarning), !planWarning.empty()); // a changed bone is a problem
}

bool ViewerApp::start(const ViewerOptions& options)
{
    glm::ivec2 framebuffer, window;
    glfwGetFramebufferSize(m_window, &framebuffer.x, &framebuffer.y);
    glfwGetWindowSize(m_window, &window.x, &window.y);
    layout(framebuffer, window);
    m_samples = options.samples;
    m_rasSurface = options.space == SurfaceSpace::Ras;
    bool ok = true;
    auto failed = [&](const std::string& message) {
        report(message, true);
        ok = false;
    };
    if (options.plan) {
        std::string warning;
        if (Status s = m_state.openPlan(*options.plan, options.mesh, &warning); !s) {
            failed(s.error());
        } else {
            planOpened(*options.plan);
            reportOpened("opened plan " + options.plan->filename().string(), warning);
        }
    } else if (options.mesh) {
        if (Status s = openAny(*options.mesh, options.iso); !s) {
            failed(s.error());
        }
    } else if (std::filesystem::exists(PLATEFIT_SAMPLE_VOLUME)) {
        // The bundled sample skull (a CT volume; bone at 2.9) so there is something to try at once.
        if (Status s = openAny(PLATEFIT_SAMPLE_VOLUME, 2.9f); !s) {
            report(s.error(), true);
        } else {
            report(withLoadingNotes("sample skull (CT at 2.9)"));
        }
    }
    if (!options.plate.empty()) {
        if (m_catalog->find(options.plate) == nullptr) {
            failed("unknown plate '" + options.plate + "' (see platefit plates)");
        } else {
            m_state.setArticle(options.plate);
        }
    }
    if (options.center && ok) {
        if (Status s = m_state.placeAt(*options.center); !s) {
            failed(s.error());
        } else if (options.angle) {
            m_state.setAngle(*options.angle);
        }
    }
    applyView(options.view);
    if (options.plan) {
        framePlates(m_state.placedPlates()); // from the direction asked for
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
            m_boneView.waitIdle();
            submitJobs();
            m_worker.waitIdle();
        }
        if (options.spin != 0.0f) {
            m_camera.rotateY(options.spin);
        }
        auto begin = Clock::now();
        std::clock_t cpuBegin = std::clock();
        frame(last ? options.screenshot : std::nullopt, options.frames == 0);
        m_stats.add(std::chrono::duration<double, std::milli>(Clock::now() - begin).count());
        m_cpuStats.add(1000.0 * static_cast<double>(std::clock() - cpuBegin) / CLOCKS_PER_SEC);
        if (last) {
            break;
        }
    }
    if (options.frames == 0 && m_wroteAutosave && !m_state.hasUnsavedChanges()) {
        m_autosave.remove(); // closed with nothing to lose: the autosave holds nothing of value
    }
    if (options.frames > 0) {
        std::printf("frame time %s\ncpu time   %s\n", m_stats.summary().c_str(),
                    m_cpuStats.summary().c_str());
    }
    return m_screenshotError.empty() ? 0 : 1;
}

void ViewerApp::layout(glm::ivec2 framebuffer, glm::ivec2 window)
{
    constexpr float panelWidth = 340.0f;
    constexpr float statusHeight = 30.0f;
    m_pixelScale = window.x > 0 ? static_cast<float>(framebuffer.x) / static_cast<float>(window.x) : 1.0f;
    int x = static_cast<int>(panelWidth * m_pixelScale);
    int bottom = static_cast<int>(statusHeight * m_pixelScale);
    m_view = glm::ivec4(x, 0, std::max(1, framebuffer.x - x), std::max(1, framebuffer.y - bottom));
}

void ViewerApp::frame(const std::optional<std::filesystem::path>& screenshot, bool interactive)
{
    if (interactive && !m_worker.busy() && !m_threshold.busy() && !m_boneView.preparing()) {
        glfwWaitEventsTimeout(0.1); // nothing moves by itself: sleep until the user acts
    } else {
        glfwPollEvents();
    }
    if (interactive && glfwWindowShouldClose(m_window) && !m_quitAnyway && m_state.hasUnsavedChanges()) {
        glfwSetWindowShouldClose(m_window, GLFW_FALSE);
        m_askingToQuit = true;
    }
    if (m_dropped) {
        std::filesystem::path path = *std::exchange(m_dropped, std::nullopt);
        if (Status s = openAny(path); !s) {
            report(s.error(), true);
        }
    }
    collectResults();
    collectSurfaces();
    if (Status s = m_boneView.poll(); !s) {
        report(s.error(), true);
    }

    glm::ivec2 framebuffer, window;
    glfwGetFramebufferSize(m_window, &framebuffer.x, &framebuffer.y);
    glfwGetWindowSize(m_window, &window.x, &window.y);
    layout(framebuffer, window);

    ImGui_ImplOpenGL3_NewFrame();
    ImGui_ImplGlfw_NewFrame();
    ImGui::NewFrame();
    drawControls();
    drawStatusLine();
    if (!m_state.hasBone() && !m_threshold.choice()) {
        drawWelcome();
    }
    drawVolumeChoice();
    drawBrowser();
    drawQuitPrompt();
    drawRestorePrompt();
    handleKeys();
    handleViewInput(); // after the panel, so a wheel notch turns the baseline drawn this frame
    tickAutosave();
    submitJobs();
    syncPlateMeshes();

    // No clear of the whole window: the renderer clears the 3D view and the
    // opaque panel and status line cover the rest (a software renderer pays per pixel).
    renderScene(screenshot.has_value());
    drawFractureLines();
    glViewport(0, 0, framebuffer.x, framebuffer.y);
    ImGui::Render();
    ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
    if (screenshot) {
        if (Status s = writeScreenshot(*screenshot, framebuffer); !s) {
            m_screenshotError = s.error();
            report(s.error(), true);
        }
    }
    glfwSwapBuffers(m_window);
}

void ViewerApp::submitJobs()
{
    for (PlateJobTicket& ticket : m_state.takeJobs(withCurrent())) {
        m_worker.submit(ticket.id, ticket.revision, std::move(ticket.job));
    }
}

void ViewerApp::collectResults()
{
    for (auto& done : m_worker.poll()) {
        m_state.acceptResult(done.key, done.revision, std::move(done.result));
    }
}

Status ViewerApp::openAny(const std::filesystem::path& path, std::optional<float> iso)
{
    if (m_state.hasUnsavedChanges() && !std::exchange(m_openAnyway, false)) {
        m_pendingOpen = PendingOpen{path, iso}; // drawQuitPrompt asks, then opens it or not
        return Done{};
    }
    const auto open = [&]() -> Status {
        dropSurfaceRequest(); // whatever is opened now supersedes a surface still being built
        if (isVolumePath(path) && !iso) {
            return chooseVolumeThreshold(path);
        }
        Status status = Done{};
        if (path.extension() == ".json") {
            std::string warning;
            status = m_state.openPlan(path, std::nullopt, &warning);
            if (status) {
                planOpened(path);
                reportOpened("opened plan " + path.filename().string(), warning);
            }
            return status;
        }
        status = m_state.openBone(path, iso, m_rasSurface ? SurfaceSpace::Ras : SurfaceSpace::Lps);
        if (status) {
            planOpened(std::nullopt);
            reportOpened("opened " + path.filename().string());
        }
        return status;
    };
    // A file too large for the memory there is fails like any bad file: the
    // state changes only once a file is read whole, so the open plan stays.
    try {
        return open();
    } catch (const std::bad_alloc&) {
        return fail("not enough memory to open " + quotedPath(path));
    }
}

void ViewerApp::boneSurfaceChanged()
{
    showBoneMesh(m_state.bone().surface->sharedMesh());
    m_boneMeshIsPreview = false;
    m_threshold.boneShown(m_state.bone());
}

void ViewerApp::planOpened(const std::optional<std::filesystem::path>& planFile, bool frameView)
{
    boneSurfaceChanged();
    m_plateMeshes.clear();
    const auto& bonePath = m_state.bone().source.path;
    m_openPath = bonePath.string();
    m_exportPath = m_state.defaultExportPath().string();
    const std::filesystem::path plan = planFile.value_or(defaultPlanPath(bonePath));
    m_planPath = plan.string();
    m_planFile = planFile;
    if (frameView) {
        applyView(StartView::Anterior);
        framePlates(m_state.placedPlates());
    }
    m_history.clear();
    if (std::exchange(m_discardAutosave, false)) {
        m_autosave.remove(); // the plan it held was given up for this one
    }
    m_autosave.follow(plan);
    autosaveSettled();
    m_restoreOffer = autosaveToRestore(m_autosave.places(), plan);
}

void ViewerApp::exportPlates()
{
    Expected<ExportResult> exported = fail("not enough memory to export to " + quotedPath(m_exportPath));
    try {
        exported = m_state.exportPlates(m_exportPath, m_separateFiles);
    } catch (const std::bad_alloc&) {
        // exported keeps its message; the old file is untouched (see AtomicFileWriter).
    }
    if (!exported) {
        report(exported.error(), true);
        return;
    }
    const std::size_t count = exported->platesWritten;
    const auto& written = exported->written;
    std::string message =
        count == 0
            ? std::string("no plate could be built")
            : "exported " + std::to_string(count) + (count == 1 ? " plate to " : " plates to ") +
                  (written.size() == 1 ? written.front().string()
                                       : std::to_string(written.size()) + " files beside " + m_exportPath);
    for (const PlateExportFailure& failure : exported->failed) {
        message += "; " + failure.describe();
    }
    report(message, !exported->failed.empty());
}

void ViewerApp::keepPlate()
{
    bool kept = false;
    recordEdit(EditKind::Keep, [&] { kept = m_state.keep(); });
    if (kept) {
        report("plate kept; place the next one (Alt+click)");
        writeAutosave(); // a kept plate is work worth keeping at once
    }
}

void ViewerApp::savePlan()
{
    Status saved = fail("not enough memory to save " + quotedPath(m_planPath));
    try {
        saved = m_state.savePlan(m_planPath);
    } catch (const std::bad_alloc&) {
        // saved keeps its message; the plates stay in the viewer.
    }
    if (Status s = saved; !s) {
        report(s.error(), true);
    } else {
        report("saved plan " + m_planPath);
        m_autosave.remove(); // the old plan's (or the bone's) autosave: the plan on disk holds it all
        m_planFile = m_planPath;
        m_autosave.follow(*m_planFile);
        m_autosave.remove(); // an older autosave of the file saved over
        autosaveSettled();
    }
}

} // namespace platefit
