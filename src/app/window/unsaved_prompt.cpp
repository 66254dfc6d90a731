// The question asked before a close, or opening another file, would lose a
// plan that changed since it was saved (FileActions::UnsavedPlan): Save plan
// and go on, go on without saving, or Cancel.
#include <utility>

#include <imgui.h>

#include "app/window/detail/file_actions.h"
#include "app/window/detail/recovery_tool.h"
#include "app/window/detail/ui_prompt.h"

namespace platefit {

void FileActions::askBeforeQuit() { m_unsaved.stage = UnsavedPlan::Stage::AskingToQuit; }

void FileActions::askBeforeOpen(const OpenRequest& request)
{
    if (m_unsaved.stage == UnsavedPlan::Stage::AskingToQuit) {
        return; // the close is asked about first, and whatever it answers, this file is not opened
    }
    m_unsaved.stage = UnsavedPlan::Stage::AskingToOpen;
    m_unsaved.open = request;
}

bool FileActions::asking() const
{
    return m_unsaved.stage == UnsavedPlan::Stage::AskingToQuit ||
           m_unsaved.stage == UnsavedPlan::Stage::AskingToOpen;
}

bool FileActions::takeDiscardAutosave() { return std::exchange(m_unsaved.discardAutosave, false); }

bool FileActions::drawUnsavedPrompt()
{
    using Stage = UnsavedPlan::Stage;
    if (!asking() || !beginPrompt("Unsaved plan", 480.0f)) {
        return false;
    }
    const bool quitting = m_unsaved.stage == Stage::AskingToQuit; // else another file is to be opened
    auto close = [&](Stage next) {
        m_unsaved.stage = next;
        ImGui::CloseCurrentPopup();
    };
    auto goOn = [&] {
        if (quitting) {
            close(Stage::Quitting);
        } else {
            close(Stage::Idle);
            m_open(m_unsaved.open, false);
        }
    };
    ImGui::TextUnformatted("The plan has changed since it was saved.");
    if (ImGui::Button(quitting ? "Save plan and quit" : "Save plan and open", ImVec2(170, 0))) {
        savePlan();
        if (!m_bench.state.hasUnsavedChanges()) {
            goOn();
        } else { // the message says why; the window stays
            close(Stage::Idle);
        }
    }
    ImGui::SameLine();
    if (ImGui::Button(quitting ? "Quit without saving" : "Open without saving", ImVec2(170, 0))) {
        if (quitting) {
            m_recovery.discard(); // the plan is given up
        } else {
            m_unsaved.discardAutosave = true; // given up once the other file has opened
        }
        goOn();
    }
    ImGui::SameLine();
    if (ImGui::Button("Cancel", ImVec2(100, 0))) {
        close(Stage::Idle);
    }
    promptNote(("Save plan writes " + m_planPath).c_str());
    ImGui::EndPopup();
    return m_unsaved.stage == Stage::Quitting;
}

} // namespace platefit
