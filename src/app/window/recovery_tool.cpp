// The autosave and the offer to restore it (see recovery_tool.h).
#include "app/window/detail/recovery_tool.h"

#include <algorithm>
#include <chrono>
#include <string>
#include <system_error>
#include <utility>

#include <imgui.h>

#include "app/window/detail/ui_prompt.h"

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

void RecoveryTool::settled()
{
    m_seen = m_bench.state.editCount();
    m_autosave.settled();
}

void RecoveryTool::planOpened(const std::filesystem::path& plan, bool discardOld)
{
    if (discardOld) {
        m_autosave.remove(); // the plan it held was given up for this one
    }
    m_autosave.follow(plan);
    settled();
    m_restoreOffer = autosaveToRestore(m_autosave.places(), plan);
}

void RecoveryTool::planSaved(const std::filesystem::path& plan)
{
    m_autosave.remove(); // the old plan's (or the bone's) autosave: the plan on disk holds it all
    m_autosave.follow(plan);
    m_autosave.remove(); // an older autosave of the file saved over
    settled();
}

void RecoveryTool::closing()
{
    if (m_wrote && !m_bench.state.hasUnsavedChanges()) {
        m_autosave.remove();
    }
}

void RecoveryTool::tick()
{
    const AppState& state = m_bench.state;
    if (!state.hasBone()) {
        return;
    }
    const auto now = Autosave::Clock::now();
    if (state.editCount() != m_seen) {
        m_seen = state.editCount();
        m_autosave.changed(now);
    }
    if (m_autosave.due(now)) {
        writeAutosave();
    }
}

void RecoveryTool::writeAutosave()
{
    // While a restore is offered, the autosave on disk is the work it offers: never written over.
    if (!m_bench.state.hasBone() || m_restoreOffer) {
        return;
    }
    m_seen = m_bench.state.editCount();
    auto written = m_autosave.write(m_bench.state.toPlan());
    if (!written) {
        m_bench.report(written.error(), true); // tried again at the next change
        return;
    }
    m_wrote = true;
}

std::optional<std::filesystem::path> RecoveryTool::drawRestorePrompt()
{
    if (!m_restoreOffer) {
        return std::nullopt;
    }
    if (!beginPrompt("Unsaved work", 420.0f)) {
        return std::nullopt;
    }
    std::optional<std::filesystem::path> restore;
    ImGui::TextWrapped("This plan has changes that were saved automatically after the plan itself: "
                       "the program did not close normally. Restore them?");
    float half = (ImGui::GetContentRegionAvail().x - ImGui::GetStyle().ItemSpacing.x) * 0.5f;
    if (ImGui::Button("Restore", ImVec2(half, 0))) {
        ImGui::CloseCurrentPopup();
        restore = std::exchange(m_restoreOffer, std::nullopt);
    }
    ImGui::SameLine();
    if (ImGui::Button("Discard them", ImVec2(half, 0))) {
        ImGui::CloseCurrentPopup();
        if (m_restoreOffer) {
            std::error_code ec;
            std::filesystem::remove(*m_restoreOffer, ec);
            m_restoreOffer.reset();
            m_bench.report("the autosaved changes were discarded");
        }
    }
    if (m_restoreOffer) {
        promptNote((m_restoreOffer->string() + ", written " + writtenAgo(*m_restoreOffer)).c_str());
    }
    ImGui::EndPopup();
    return restore;
}

void RecoveryTool::restored()
{
    m_restoreOffer.reset();      // the autosave just restored is newer than the plan still
    m_bench.state.markUnsaved(); // the plan's file does not hold this yet
    m_seen = m_bench.state.editCount();
}

} // namespace platefit
