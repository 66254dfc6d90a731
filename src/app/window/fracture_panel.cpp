// What the Fracture tool draws: its toggle and rows in the panel, and the
// plan's lines over the 3D view.
#include <algorithm>
#include <cstdio>
#include <new>
#include <string>
#include <vector>

#include <imgui.h>

#include "app/window/detail/fracture_tool.h"
#include "app/window/detail/ui_section.h"
#include "core/limits.h"

namespace platefit {
namespace {

const ImU32 lineRed = IM_COL32(235, 45, 35, 255);
const ImU32 drawnLineRed = IM_COL32(255, 120, 100, 255); // the line points are being added to
const ImU32 lineOutline = IM_COL32(60, 10, 8, 255);

} // namespace

void FractureTool::drawToggle(ImVec2 size)
{
    if (toggleButton("Fracture", m_on, size)) {
        if (m_on) {
            stopDrawing();
        }
        m_on = !m_on;
    }
    if (ImGui::IsItemHovered()) {
        ImGui::SetTooltip("Fracture tool: Alt+click draws a fracture line on the bone.\n"
                          "Off, an Alt+click near a line places the plate across it.");
    }
}

void FractureTool::drawPanel()
{
    AppState& state = m_bench.state;
    const auto& lines = state.fractures();
    if (m_selected && *m_selected >= lines.size()) {
        m_selected.reset(); // gone with an undo or a new plan
    }
    if (m_on) {
        ImGui::PushTextWrapPos(0.0f);
        const std::string help = state.drawnLine()
                                     ? "Alt+click adds a point, " + keyNames(KeyCommand::Confirm) +
                                           " ends the line, " + keyNames(KeyCommand::RemovePoint) +
                                           " removes a point"
                                     : "Alt+click on the bone starts a fracture line";
        ImGui::TextDisabled("%s", help.c_str());
        ImGui::PopTextWrapPos();
    }
    std::optional<std::size_t> remove;
    std::optional<std::size_t> split;
    const std::vector<FractureLine>& traced = state.tracedLines();
    for (std::size_t i = 0; i < lines.size(); ++i) {
        ImGui::PushID(static_cast<int>(i));
        const float length = i < traced.size() ? traced[i].length() : 0.0f;
        char label[96];
        std::snprintf(label, sizeof label, "Fracture %zu   %zu points   %.0f mm", i + 1,
                      lines[i].points.size(), double(length));
        const bool selected = m_selected == i;
        const bool drawing = state.drawnLine() == i;
        const float button = 105.0f;
        if (drawing) { // in the lighter red it is drawn in
            ImGui::PushStyleColor(ImGuiCol_Text, ImGui::ColorConvertU32ToFloat4(drawnLineRed));
        }
        if (ImGui::Selectable(label, selected, 0, ImVec2(ImGui::GetContentRegionAvail().x - button, 0))) {
            m_selected = selected ? std::nullopt : std::optional<std::size_t>(i);
        }
        if (drawing) {
            ImGui::PopStyleColor();
            if (ImGui::IsItemHovered()) {
                ImGui::SetTooltip("Being drawn: %s or a double-click ends it",
                                  keyNames(KeyCommand::Confirm).c_str());
            }
        }
        ImGui::SameLine();
        if (ImGui::SmallButton(lines[i].splitsBone ? "Join" : "Split")) {
            split = i;
        }
        if (ImGui::IsItemHovered()) {
            ImGui::SetTooltip(lines[i].splitsBone
                                  ? "The bone is split along this line: join it again"
                                  : "Split the bone along this line, through the bone along its normals,\n"
                                    "for a crack the scan did not separate: each side becomes a fragment\n"
                                    "of its own (FRAGMENTS). Draw the line across the bone to its edges.");
        }
        ImGui::SameLine();
        if (ImGui::SmallButton("Delete")) {
            remove = i;
        }
        ImGui::PopID();
    }
    if (split) {
        toggleSplit(*split);
    }
    if (remove) {
        m_bench.recordEdit(EditKind::FractureLine, [&] { state.removeFracture(*remove); });
        m_selected.reset();
        m_bench.report(lineLabel(*remove) + " deleted (" + keyNames(KeyCommand::Undo) + " brings it back)");
    }

    const PlateSlot& current = state.current();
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

void FractureTool::toggleSplit(std::size_t line)
{
    AppState& state = m_bench.state;
    const bool splits = !state.fractures()[line].splitsBone;
    const auto shown = state.bone().surface;
    Status done = Done{};
    try {
        m_bench.recordEdit(EditKind::FractureLine, [&] { done = state.setSplitsBone(line, splits); });
    } catch (const std::bad_alloc&) {
        done = fail("not enough memory to split the bone");
    }
    if (!done) {
        m_bench.report(lineLabel(line) + ": " + done.error(), true);
        return;
    }
    if (state.bone().surface != shown) {
        m_bench.showBoneMesh(state.bone().surface->sharedMesh());
    }
    const std::size_t pieces = state.fragments().size();
    m_bench.report(lineLabel(line) + (splits ? " splits the bone: " : " no longer splits the bone: ") +
                   std::to_string(pieces) + (pieces == 1 ? " fragment" : " fragments"));
}

void FractureTool::drawLines()
{
    const std::vector<FractureLine>& lines = m_bench.state.tracedLines();
    if (lines.empty() || m_bench.boneMeshIsPreview) {
        return;
    }
    ImDrawList* draw = ImGui::GetBackgroundDrawList();
    const glm::ivec4& rect = m_bench.view.rect();
    const float scale = 1.0f / m_bench.view.pixelScale();
    const glm::ivec2 viewport = m_bench.view.size();
    // A point of the view in window coordinates; empty behind the camera.
    auto onScreen = [&](const glm::vec3& p) -> std::optional<ImVec2> {
        const glm::vec3 pixel = m_bench.view.camera().project(p, viewport);
        if (pixel.z < 0.0f || pixel.z > 1.0f) {
            return std::nullopt;
        }
        return ImVec2((rect.x + pixel.x) * scale, (rect.y + pixel.y) * scale);
    };
    draw->PushClipRect(ImVec2(rect.x * scale, rect.y * scale),
                       ImVec2((rect.x + rect.z) * scale, (rect.y + rect.w) * scale));
    for (std::size_t i = 0; i < lines.size(); ++i) {
        const bool highlighted = m_selected == i;
        const ImU32 colour = m_bench.state.drawnLine() == i ? drawnLineRed : lineRed;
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
