// Taking work back and not losing it: undo and redo (EditHistory's glue: the
// view follows the plan restored), the autosave written while the plan is
// edited, and the offer to restore an autosave newer than the plan just opened.
#include <algorithm>
#include <chrono>
#include <string>
#include <system_error>
#include <utility>

#include <imgui.h>

#include "app/ui_prompt.h"
#include "app/viewer_app.h"

namespace platefit {
namespace {

// "3 min ago": when a file was last written, as a person says it.
std::string writtenAgo(const std::filesystem::path& path)
{
    std::error_code ec;
    const auto written = std::filesystem::last_write_time(path, ec);
    if (ec) {
        return "earlier";
    }
    const auto seconds = std::chrono::duration_cast<std::chrono::seconds>(
                             std::filesystem::file_time_type::clock::now() - written)
                             .count();
    const auto [amount, unit] = seconds < 120      ? std::pair(seconds, "s")
                                : seconds < 7200   ? std::pair(seconds / 60, "min")
                                : seconds < 172800 ? std::pair(seconds / 3600, "h")
                                                   : std::pair(seconds / 86400, "days");
    return std::to_string(std::max<long long>(amount, 0)) + " " + unit + " ago";
}

} // namespace

void ViewerApp::undo() { travel(true); }

void ViewerApp::redo() { travel(false); }

void ViewerApp::travel(bool back)
{
    if (m_threshold.choice()) {
        report("open or cancel the new volume first", true); // the plan is not shown meanwhile
        return;
    }
    m_history.end(m_state); // a drag still going on is a step to undo
    m_drag = m_drag == Drag::Marker ? Drag::None : m_drag;
    const std::optional<EditKind> kind = back ? m_history.nextUndo() : m_history.nextRedo();
    if (!kind) {
        report(back ? "nothing to undo" : "nothing to redo");
        return;
    }
    const auto shown = m_state.bone().surface;
    m_threshold.drop(); // a surface still on its way at another threshold would undo the undo
    if (back) {
        m_history.undo(m_state);
    } else {
        m_history.redo(m_state);
    }
    // The bone of another threshold comes back as it was kept: shown again, not rebuilt.
    if (m_state.bone().surface != shown || m_boneMeshIsPreview) {
        boneSurfaceChanged();
    }
    m_hoveredMarker = -1;
    report(std::string(back ? "undid " : "redid ") + editName(*kind));
}

void ViewerApp::drawUndoButtons()
{
    const ImGuiStyle& style = ImGui::GetStyle();
    const float width = ImGui::CalcTextSize("Undo").x + ImGui::CalcTextSize("Redo").x +
                        4.0f * style.FramePadding.x + style.ItemSpacing.x;
    ImGui::SameLine(ImGui::GetWindowContentRegionMax().x - width);
    const bool choosing = m_threshold.choice().has_value();
    auto button = [&](const char* label, std::optional<EditKind> next, const char* keys) {
        ImGui::BeginDisabled(!next || choosing);
        const bool pressed = ImGui::SmallButton(label);
        if (ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled)) {
            if (next) {
                ImGui::SetTooltip("%s %s (%s)", label, editName(*next), keys);
            } else {
                ImGui::SetTooltip("Nothing to %s (%s)", label[0] == 'U' ? "undo" : "redo", keys);
            }
        }
        ImGui::EndDisabled();
        return pressed;
    };
    if (button("Undo", m_history.nextUndo(), "Ctrl+Z")) {
        undo();
    }
    ImGui::SameLine();
    if (button("Redo", m_history.nextRedo(), "Ctrl+Shift+Z or Ctrl+Y")) {
        redo();
    }
}

void ViewerApp::autosaveSettled()
{
    m_autosaveSeen = m_state.editCount();
    m_autosave.settled();
}

void ViewerApp::tickAutosave()
{
    if (!m_state.hasBone()) {
        return;
    }
    const auto now = Autosave::Clock::now();
    if (m_state.editCount() != m_autosaveSeen) {
        m_autosaveSeen = m_state.editCount();
        m_autosave.changed(now);
    }
    if (m_autosave.due(now)) {
        writeAutosave();
    }
}

void ViewerApp::writeAutosave()
{
    // While a restore is offered, the autosave on disk is the work it offers: never written over.
    if (!m_state.hasBone() || m_restoreOffer) {
        return;
    }
    m_autosaveSeen = m_state.editCount();
    auto written = m_autosave.write(m_state.toPlan());
    if (!written) {
        report(written.error(), true); // tried again at the next change
        return;
    }
    m_wroteAutosave = true;
}

void ViewerApp::drawRestorePrompt()
{
    if (!m_restoreOffer) {
        return;
    }
    if (!beginPrompt("Unsaved work", 420.0f)) {
        return;
    }
    ImGui::TextWrapped("This plan has changes that were saved automatically after the plan itself: "
                       "the program did not close normally. Restore them?");
    float half = (ImGui::GetContentRegionAvail().x - ImGui::GetStyle().ItemSpacing.x) * 0.5f;
    if (ImGui::Button("Restore", ImVec2(half, 0))) {
        ImGui::CloseCurrentPopup();
        restoreAutosave();
    }
    ImGui::SameLine();
    if (ImGui::Button("Discard them", ImVec2(half, 0))) {
        ImGui::CloseCurrentPopup();
        std::error_code ec;
        std::filesystem::remove(*m_restoreOffer, ec);
        m_restoreOffer.reset();
        report("the autosaved changes were discarded");
    }
    if (m_restoreOffer) {
        promptNote((m_restoreOffer->string() + ", written " + writtenAgo(*m_restoreOffer)).c_str());
    }
    ImGui::EndPopup();
}

void ViewerApp::restoreAutosave()
{
    if (!m_restoreOffer) {
        return;
    }
    const std::filesystem::path autosave = *std::exchange(m_restoreOffer, std::nullopt);
    const std::optional<std::filesystem::path> planFile = m_planFile; // the plan's own file stays its file
    std::string warning;
    if (Status s = m_state.openPlan(autosave, std::nullopt, &warning); !s) {
        report(s.error(), true);
        return;
    }
    planOpened(planFile);
    m_restoreOffer.reset(); // the autosave just restored is newer than the plan still
    m_state.markUnsaved();  // the plan's file does not hold this yet
    m_autosaveSeen = m_state.editCount();
    reportOpened("restored the autosave " + autosave.filename().string(), warning);
}

} // namespace platefit
