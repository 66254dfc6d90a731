// The status line (see status_line.h).
#include "app/window/detail/status_line.h"

#include <cstdio>
#include <vector>

#include <imgui.h>

#include "app/window/detail/ui_colours.h"

namespace platefit {

void StatusLine::report(const std::string& message, bool error)
{
    m_message = message;
    m_isError = error;
    if (error) {
        std::fprintf(stderr, "platefit: %s\n", message.c_str());
    }
}

std::string withLoadingNotes(const Bone& bone, const std::string& message, const std::string& planWarning)
{
    std::vector<std::string> warnings = bone.report.warnings;
    if (!planWarning.empty()) {
        warnings.insert(warnings.begin(), planWarning);
    }
    std::string text = message;
    for (const std::string& warning : warnings) {
        text += (text == message ? ": " : "; ") + warning;
    }
    return text;
}

void StatusLine::reportOpened(const Bone& bone, const std::string& message, const std::string& planWarning)
{
    for (const std::string& warning : bone.report.warnings) {
        std::fprintf(stderr, "platefit: warning: %s\n", warning.c_str()); // once, when it is opened
    }
    report(withLoadingNotes(bone, message, planWarning), !planWarning.empty()); // a changed bone is a problem
}

bool StatusLine::draw(const ViewCamera& view, const AppState& state, const Shown& shown) const
{
    bool cancel = false;
    const glm::ivec4& rect = view.rect();
    float scale = 1.0f / view.pixelScale();
    float top = (rect.y + rect.w) * scale;
    ImVec2 size = ImGui::GetIO().DisplaySize;
    ImGui::SetNextWindowPos(ImVec2(0, top));
    ImGui::SetNextWindowSize(ImVec2(size.x, size.y - top));
    ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, ImVec2(12, 6));
    ImGui::PushStyleColor(ImGuiCol_WindowBg, ImVec4(0.09f, 0.10f, 0.11f, 1.0f));
    ImGui::Begin("Status", nullptr,
                 ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoSavedSettings |
                     ImGuiWindowFlags_NoBringToFrontOnFocus);
    if (state.hasBone()) {
        const Bone& bone = state.bone();
        // The frame, always in sight: a surface declared RAS has been mirrored into LPS.
        const bool mirrored = !bone.volume && bone.source.space == SurfaceSpace::Ras;
        ImGui::Text("%s  |  %zu triangles  |  %s", bone.source.path.filename().string().c_str(),
                    bone.mesh().triangles.size(), mirrored ? "RAS, shown as LPS" : "LPS");
    } else {
        ImGui::TextDisabled("no bone surface open");
    }
    if (shown.buildsIso) {
        ImGui::SameLine(0.0f, 24.0f);
        ImGui::TextColored(goldColour, "bone surface at %g:", *shown.buildsIso);
        const TaskProgress::Reading reading = shown.surfaceProgress.value_or(TaskProgress::Reading{});
        const std::string label = (reading.stage.empty() ? std::string("starting") : reading.stage) + " " +
                                  std::to_string(static_cast<int>(100.0 * reading.fraction)) + "%";
        ImGui::SameLine();
        ImGui::ProgressBar(static_cast<float>(reading.fraction), ImVec2(220.0f, 0.0f), label.c_str());
        ImGui::SameLine();
        cancel = ImGui::SmallButton("Cancel##surface");
    }
    for (const Shown::Task& task : shown.tasks) {
        // Until the work first reports, no percentage (a template's export fills the bar twice: its plates,
        // then its templates).
        const std::string label =
            task.what + (task.progress.stage.empty()
                             ? std::string("...")
                             : " " + std::to_string(static_cast<int>(100.0 * task.progress.fraction)) + "%");
        ImGui::SameLine(0.0f, 24.0f);
        ImGui::ProgressBar(static_cast<float>(task.progress.fraction), ImVec2(220.0f, 0.0f), label.c_str());
    }
    if (shown.buildsPlates) {
        ImGui::SameLine(0.0f, 24.0f);
        ImGui::TextColored(goldColour, "building plates...");
    }
    if (!m_message.empty()) {
        ImGui::SameLine(0.0f, 24.0f);
        if (m_isError) {
            ImGui::TextColored(errorColour, "%s", m_message.c_str());
        } else {
            ImGui::TextUnformatted(m_message.c_str());
        }
    }
    // Last: the mouse's hint is long, and the work's Cancel must stay in a narrow window.
    ImGui::SameLine(0.0f, 24.0f);
    ImGui::TextDisabled("%s", shown.hint.c_str());
    ImGui::End();
    ImGui::PopStyleColor();
    ImGui::PopStyleVar();
    return cancel;
}

} // namespace platefit
