// The Fracture tool: fracture lines drawn on the bone a point at a time (Alt+click
// adds one, Backspace takes it back, Enter or a double-click ends the line), the
// list of the plan's lines, a plate placed across a line by an Alt+click near it,
// and the second plate of the pair. Every change is one undo step; a failure is
// a message in the status line.
#include <algorithm>
#include <cstdio>

#include <imgui.h>

#include "app/ui_section.h"
#include "app/viewer_app.h"
#include "core/limits.h"

namespace platefit {
namespace {

const ImU32 lineRed = IM_COL32(235, 45, 35, 255);
const ImU32 drawnLineRed = IM_COL32(255, 120, 100, 255); // the line points are being added to
const ImU32 lineOutline = IM_COL32(60, 10, 8, 255);

std::string lineLabel(std::size_t index) { return "fracture " + std::to_string(index + 1); }

} // namespace

void ViewerApp::pickPoint(const glm::vec3& point)
{
    Status done = Done{};
    if (m_fractureTool) {
        recordEdit(EditKind::FractureLine, [&] { done = m_state.addFracturePoint(point); });
    } else if (const std::optional<std::size_t> line = m_state.fractureNear(point)) {
        recordEdit(EditKind::Place, [&] { done = m_state.placeAcross(*line, point); });
        if (done) {
            report("plate placed across " + lineLabel(*line) + "; the wheel turns it");
        }
    } else {
        recordEdit(EditKind::Place, [&] { done = m_state.placeAt(point); });
    }
    if (!done) {
        report(done.error(), true);
    }
}

void ViewerApp::endFractureLine()
{
    const std::optional<std::size_t> line = m_state.drawnLine();
    Status ended = Done{};
    recordEdit(EditKind::FractureLine, [&] { ended = m_state.endFractureLine(); });
    if (!ended) {
        report(ended.error(), true);
    } else {
        report(lineLabel(*line) + " ended; turn the Fracture tool off and Alt+click near it to place a plate "
                                  "across it");
    }
}

void ViewerApp::stopDrawingLine()
{
    const std::optional<std::size_t> line = m_state.drawnLine();
    AppState::StoppedLine stopped = AppState::StoppedLine::None;
    recordEdit(EditKind::FractureLine, [&] { stopped = m_state.stopDrawingLine(); });
    if (stopped == AppState::StoppedLine::Ended) {
        report(lineLabel(*line) + " ended; Alt+click near it to place a plate across it");
    } else if (stopped == AppState::StoppedLine::Removed) {
        report(lineLabel(*line) + " had one point only, and is removed (a line needs two)");
    }
}

void ViewerApp::removeFracturePoint()
{
    bool removed = false;
    recordEdit(EditKind::FractureLine, [&] { removed = m_state.removeFracturePoint(); });
    if (!removed) {
        report("no fracture line is being drawn");
    }
}

void ViewerApp::addParallelPlate()
{
    const float offset = m_parallelTowardFirst ? -m_parallelOffset : m_parallelOffset;
    Status added = Done{};
    recordEdit(EditKind::Parallel, [&] { added = m_state.addParallelPlate(offset); });
    if (!added) {
        report(added.error(), true);
    } else {
        report("plate kept; the second plate of the pair is placed " + std::to_string(int(m_parallelOffset)) +
               " mm along the line");
        writeAutosave(); // a kept plate is work worth keeping at once
    }
}

void ViewerApp::drawFractureTool()
{
    const auto& lines = m_state.fractures();
    if (m_selectedFracture && *m_selectedFracture >= lines.size()) {
        m_selectedFracture.reset(); // gone with an undo or a new plan
    }
    if (m_fractureTool) {
        ImGui::PushTextWrapPos(0.0f);
        ImGui::TextDisabled(m_state.drawnLine() ? "Alt+click adds a point, Enter ends the line, Backspace "
                                                  "removes a point"
                                                : "Alt+click on the bone starts a fracture line");
        ImGui::PopTextWrapPos();
    }
    std::optional<std::size_t> remove;
    const std::vector<FractureLine>& traced = m_state.tracedLines();
    for (std::size_t i = 0; i < lines.size(); ++i) {
        ImGui::PushID(static_cast<int>(i));
        const float length = i < traced.size() ? traced[i].length() : 0.0f;
        char label[96];
        std::snprintf(label, sizeof label, "Fracture %zu   %zu points   %.0f mm", i + 1,
                      lines[i].points.size(), double(length));
        const bool selected = m_selectedFracture == i;
        const bool drawing = m_state.drawnLine() == i;
        const float button = 60.0f;
        if (drawing) { // in the lighter red it is drawn in
            ImGui::PushStyleColor(ImGuiCol_Text, ImGui::ColorConvertU32ToFloat4(drawnLineRed));
        }
        if (ImGui::Selectable(label, selected, 0, ImVec2(ImGui::GetContentRegionAvail().x - button, 0))) {
            m_selectedFracture = selected ? std::nullopt : std::optional<std::size_t>(i);
        }
        if (drawing) {
            ImGui::PopStyleColor();
            if (ImGui::IsItemHovered()) {
                ImGui::SetTooltip("Being drawn: Enter or a double-click ends it");
            }
        }
        ImGui::SameLine();
        if (ImGui::SmallButton("Delete")) {
            remove = i;
        }
        ImGui::PopID();
    }
    if (remove) {
        recordEdit(EditKind::FractureLine, [&] { m_state.removeFracture(*remove); });
        m_selectedFracture.reset();
        report(lineLabel(*remove) + " deleted (Ctrl+Z brings it back)");
    }

    const PlateSlot& current = m_state.current();
    if (!current.placed || !current.planned.across) {
        return;
    }
    const float half = (ImGui::GetContentRegionAvail().x - ImGui::GetStyle().ItemSpacing.x) * 0.5f;
    if (ImGui::Button("Add parallel plate", ImVec2(half, 0))) {
        addParallelPlate();
    }
    if (ImGui::IsItemHovered()) {
        ImGui::SetTooltip("Keeps this plate and places a second one of the same model along the line");
    }
    ImGui::SameLine();
    ImGui::SetNextItemWidth(half - ImGui::CalcTextSize("mm").x - ImGui::GetStyle().ItemSpacing.x);
    ImGui::InputFloat("mm", &m_parallelOffset, 1.0f, 5.0f, "%.0f");
    m_parallelOffset =
        std::clamp(m_parallelOffset, float(limits::kParallelMm.min), float(limits::kParallelMm.max));
    ImGui::TextDisabled("toward the line's");
    ImGui::SameLine();
    if (ImGui::RadioButton("first point", m_parallelTowardFirst)) {
        m_parallelTowardFirst = true;
    }
    ImGui::SameLine();
    if (ImGui::RadioButton("last point", !m_parallelTowardFirst)) {
        m_parallelTowardFirst = false;
    }
}

void ViewerApp::drawFractureLines()
{
    const std::vector<FractureLine>& lines = m_state.tracedLines();
    if (lines.empty() || m_boneMeshIsPreview) {
        return;
    }
    ImDrawList* draw = ImGui::GetBackgroundDrawList();
    const float scale = 1.0f / m_pixelScale;
    const glm::ivec2 viewport(m_view.z, m_view.w);
    // A point of the view in window coordinates; empty behind the camera.
    auto onScreen = [&](const glm::vec3& p) -> std::optional<ImVec2> {
        const glm::vec3 pixel = m_camera.project(p, viewport);
        if (pixel.z < 0.0f || pixel.z > 1.0f) {
            return std::nullopt;
        }
        return ImVec2((m_view.x + pixel.x) * scale, (m_view.y + pixel.y) * scale);
    };
    draw->PushClipRect(ImVec2(m_view.x * scale, m_view.y * scale),
                       ImVec2((m_view.x + m_view.z) * scale, (m_view.y + m_view.w) * scale));
    for (std::size_t i = 0; i < lines.size(); ++i) {
        const bool highlighted = m_selectedFracture == i;
        const ImU32 colour = m_state.drawnLine() == i ? drawnLineRed : lineRed;
        const float width = highlighted ? 5.0f : 3.0f;
        std::vector<ImVec2> run; // a stretch of the line in front of the camera
        auto flush = [&] {
            if (run.size() > 1) {
                draw->AddPolyline(run.data(), static_cast<int>(run.size()), lineOutline, 0, width + 2.0f);
                draw->AddPolyline(run.data(), static_cast<int>(run.size()), colour, 0, width);
            }
            run.clear();
        };
        for (const BaselineSample& sample : lines[i].path) {
            if (auto at = onScreen(sample.p)) {
                run.push_back(*at);
            } else {
                flush();
            }
        }
        flush();
        for (const glm::vec3& point : lines[i].points) {
            if (auto at = onScreen(point)) {
                draw->AddCircleFilled(*at, width + 2.0f, lineOutline);
                draw->AddCircleFilled(*at, width + 0.5f, colour);
            }
        }
    }
    draw->PopClipRect();
}

} // namespace platefit
