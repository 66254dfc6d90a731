// What the viewer shows besides the Controls panel: the status line at the
// bottom, the welcome screen, the file browser and the unsaved-plan prompt
// (before quitting or opening another file).
#include <utility>

#include <GLFW/glfw3.h>
#include <imgui.h>

#include "app/ui_colours.h"
#include "app/ui_prompt.h"
#include "app/viewer_app.h"

namespace platefit {

void ViewerApp::browseToOpen()
{
    m_browseFor = Browse::Open;
    m_browser.open(m_openPath, "Open a bone surface or plan", false,
                   BrowserOption{"RAS surface (mirror x, y)",
                                 "The surface file is in RAS (+x right, +y anterior), as older 3D Slicer\n"
                                 "exports are: it is mirrored in x and y into LPS (+x the patient's left,\n"
                                 "+y posterior). CT volumes and plans say their own orientation.",
                                 &m_rasSurface});
}

void ViewerApp::drawBrowser()
{
    auto chosen = m_browser.draw();
    if (!chosen) {
        return;
    }
    switch (m_browseFor) {
    case Browse::Open:
        m_openPath = chosen->string();
        if (Status s = openAny(*chosen); !s) {
            report(s.error(), true);
        }
        break;
    case Browse::SavePlan:
        m_planPath = chosen->string();
        savePlan();
        break;
    case Browse::Export: m_exportPath = chosen->string(); break;
    }
}

void ViewerApp::drawStatusLine()
{
    float scale = 1.0f / m_pixelScale;
    float top = (m_view.y + m_view.w) * scale;
    ImVec2 size = ImGui::GetIO().DisplaySize;
    ImGui::SetNextWindowPos(ImVec2(0, top));
    ImGui::SetNextWindowSize(ImVec2(size.x, size.y - top));
    ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, ImVec2(12, 6));
    ImGui::PushStyleColor(ImGuiCol_WindowBg, ImVec4(0.09f, 0.10f, 0.11f, 1.0f));
    ImGui::Begin("Status", nullptr,
                 ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoSavedSettings |
                     ImGuiWindowFlags_NoBringToFrontOnFocus);
    if (m_state.hasBone()) {
        const Bone& bone = m_state.bone();
        // The frame, always in sight: a surface declared RAS has been mirrored into LPS.
        const bool mirrored = !bone.volume && bone.source.space == SurfaceSpace::Ras;
        ImGui::Text("%s  |  %zu triangles  |  %s", bone.source.path.filename().string().c_str(),
                    bone.mesh().triangles.size(), mirrored ? "RAS, shown as LPS" : "LPS");
    } else {
        ImGui::TextDisabled("no bone surface open");
    }
    ImGui::SameLine(0.0f, 24.0f);
    ImGui::TextDisabled("%s", mouseHint().c_str());
    if (auto iso = m_threshold.pendingIso()) {
        ImGui::SameLine(0.0f, 24.0f);
        ImGui::TextColored(goldColour, "building the bone surface at %g...", *iso);
    }
    if (m_worker.busy() || m_state.building(withCurrent())) {
        ImGui::SameLine(0.0f, 24.0f);
        ImGui::TextColored(goldColour, "building plates...");
    }
    if (!m_message.empty()) {
        ImGui::SameLine(0.0f, 24.0f);
        if (m_messageIsError) {
            ImGui::TextColored(errorColour, "%s", m_message.c_str());
        } else {
            ImGui::TextUnformatted(m_message.c_str());
        }
    }
    ImGui::End();
    ImGui::PopStyleColor();
    ImGui::PopStyleVar();
}

void ViewerApp::drawWelcome()
{
    float scale = 1.0f / m_pixelScale;
    ImVec2 centre((m_view.x + m_view.z * 0.5f) * scale, (m_view.y + m_view.w * 0.5f) * scale);
    ImGui::SetNextWindowPos(centre, ImGuiCond_Always, ImVec2(0.5f, 0.5f));
    ImGui::SetNextWindowSize(ImVec2(420, 0));
    ImGui::Begin("Welcome", nullptr,
                 ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoSavedSettings);
    ImGui::TextColored(goldColour, "platefit");
    ImGui::TextWrapped("Open the patient's bone surface (STL or OBJ from CT) or a saved plan to begin.");
    ImGui::Spacing();
    if (ImGui::Button("Open...", ImVec2(-1, 0))) {
        browseToOpen();
    }
    ImGui::TextDisabled("or drop a file onto this window");
    ImGui::End();
}

void ViewerApp::drawQuitPrompt()
{
    if (!m_askingToQuit && !m_pendingOpen) {
        return;
    }
    if (!beginPrompt("Unsaved plan", 480.0f)) {
        return;
    }
    const bool quitting = m_askingToQuit; // else another file is to be opened in its place
    ImGui::TextUnformatted("The plan has changed since it was saved.");
    auto close = [this] {
        m_askingToQuit = false;
        ImGui::CloseCurrentPopup();
    };
    auto goOn = [&] {
        close();
        if (quitting) {
            m_quitAnyway = true;
            glfwSetWindowShouldClose(m_window, GLFW_TRUE);
        } else if (m_pendingOpen) {
            const PendingOpen open = *std::exchange(m_pendingOpen, std::nullopt);
            m_openAnyway = true;
            if (Status s = openAny(open.path, open.iso); !s) {
                report(s.error(), true);
            }
        }
    };
    if (ImGui::Button(quitting ? "Save plan and quit" : "Save plan and open", ImVec2(170, 0))) {
        savePlan();
        if (!m_state.hasUnsavedChanges()) {
            goOn();
        } else { // the message says why; the window stays
            close();
            m_pendingOpen.reset();
        }
    }
    ImGui::SameLine();
    if (ImGui::Button(quitting ? "Quit without saving" : "Open without saving", ImVec2(170, 0))) {
        if (quitting) {
            m_autosave.remove(); // the plan is given up
        } else {
            m_discardAutosave = true; // given up once the other file has opened
        }
        goOn();
    }
    ImGui::SameLine();
    if (ImGui::Button("Cancel", ImVec2(100, 0))) {
        close();
        m_pendingOpen.reset();
    }
    promptNote(("Save plan writes " + m_planPath).c_str());
    ImGui::EndPopup();
}

} // namespace platefit
