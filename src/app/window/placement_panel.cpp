// The panel's sections of the placement tool: the placement of the current
// plate and the kept plates (the plate models are plate_model_panel.cpp's).
// Every button calls into AppState or the camera; each edit is one undo step.
#include <algorithm>
#include <cstdio>

#include <imgui.h>

#include "app/window/detail/fit_panel.h"
#include "app/window/detail/placement_tool.h"
#include "app/window/detail/ui_colours.h"
#include "app/window/detail/ui_section.h"

namespace platefit {

ImVec2 PlacementTool::drawModeButtons()
{
    section("PLACEMENT");
    const float spacing = ImGui::GetStyle().ItemSpacing.x;
    const ImVec2 third((ImGui::GetContentRegionAvail().x - 2.0f * spacing) / 3.0f, 0);
    bool altHeld = ImGui::GetIO().KeyAlt;
    if (toggleButton("Pick", m_pickToggle || altHeld, third)) {
        m_pickToggle = true;
    }
    ImGui::SameLine();
    if (toggleButton("View", !m_pickToggle && !altHeld, third)) {
        m_pickToggle = false;
    }
    ImGui::SameLine();
    return third;
}

void PlacementTool::drawPlacement()
{
    AppState& state = m_bench.state;
    EditHistory& history = m_bench.history;
    const float spacing = ImGui::GetStyle().ItemSpacing.x;
    float half = (ImGui::GetContentRegionAvail().x - spacing) * 0.5f;
    ImGui::SetNextItemWidth(half);
    ImGui::InputFloat("Wheel step", &m_wheelStep, 1.0f, 5.0f, "%.1f deg");
    m_wheelStep = std::clamp(m_wheelStep, 0.1f, 90.0f);

    const PlateSlot& current = state.current();
    if (current.placed) {
        float angle = state.angle();
        ImGui::SetNextItemWidth(half);
        const bool changed = ImGui::DragFloat("Angle", &angle, 0.5f, 0.0f, 0.0f, "%.1f deg");
        // One undo step per drag of the field: it begins before the plan changes.
        if (ImGui::IsItemActivated() || (changed && !history.open())) {
            history.begin(EditKind::Turn, state, EditHistory::Clock::now());
        }
        if (changed) {
            state.setAngle(angle);
        }
        if (ImGui::IsItemDeactivated()) {
            history.end(state);
        }
    }
    ImGui::Checkbox("Show plate", &m_showPlate);
    ImGui::SameLine();
    ImGui::Checkbox("Colour by gap", &m_colourByGap);
    if (m_showPlate && current.placed && current.builtRevision != current.revision) {
        ImGui::SameLine();
        ImGui::TextColored(goldColour, "building...");
    }
    ImGui::BeginDisabled(!current.placed);
    if (ImGui::Button("Keep plate", ImVec2(half, 0))) {
        keepPlate();
    }
    if (ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled)) {
        ImGui::SetTooltip("%s", keyNames(KeyCommand::KeepPlate).c_str());
    }
    ImGui::EndDisabled();
    ImGui::SameLine();
    ImGui::BeginDisabled(!state.hasEditedMarkers());
    if (ImGui::Button("Reset markers", ImVec2(half, 0))) {
        m_bench.recordEdit(EditKind::ResetMarkers, [&] { state.resetMarkers(); });
    }
    ImGui::EndDisabled();

    if (!current.placed) {
        ImGui::TextDisabled("Alt+click on the bone to place the plate");
        return;
    }
    const glm::vec3& c = current.geometry.placement.centre;
    ImGui::TextDisabled("Centre %.1f, %.1f, %.1f mm", c.x, c.y, c.z);
    const std::string& problem = !current.geometry.problem.empty()           ? current.geometry.problem
                                 : current.builtRevision == current.revision ? current.buildProblem
                                                                             : std::string();
    if (!problem.empty()) {
        ImGui::PushTextWrapPos(0.0f);
        ImGui::TextColored(errorColour, "%s", problem.c_str());
        ImGui::PopTextWrapPos();
    }
}

void PlacementTool::drawKeptList()
{
    AppState& state = m_bench.state;
    const auto& kept = state.kept();
    char title[48];
    std::snprintf(title, sizeof title, "KEPT PLATES (%zu)", kept.size());
    section(title);
    if (kept.empty()) {
        ImGui::TextDisabled("Keep a placed plate to add it here");
        return;
    }
    std::optional<std::size_t> remove, makeCurrent;
    ImGui::BeginChild("kept", ImVec2(0, std::min(4.0f, static_cast<float>(kept.size())) *
                                                ImGui::GetFrameHeightWithSpacing() +
                                            4.0f));
    for (std::size_t i = 0; i < kept.size(); ++i) {
        ImGui::PushID(static_cast<int>(i));
        const PlateSpec* spec = m_bench.catalog->find(kept[i].planned.id);
        const PlateSlot& slot = kept[i];
        bool failed = slot.builtRevision == slot.revision && !slot.implant;
        const char* built = slot.implant ? "" : failed ? "  (not built)" : "  (building)";
        char label[96];
        std::snprintf(label, sizeof label, "%zu   %s   %.0f mm%s", i + 1, slot.planned.id.c_str(),
                      spec ? spec->overallLength() : 0.0f, built);
        if (failed) {
            ImGui::PushStyleColor(ImGuiCol_Text, errorColour);
        }
        drawVerdictDot(slot);
        ImGui::SameLine();
        float buttons = 110.0f;
        bool selected = state.selected() == i;
        if (ImGui::Selectable(label, selected, 0, ImVec2(ImGui::GetContentRegionAvail().x - buttons, 0))) {
            state.select(selected ? std::nullopt : std::optional<std::size_t>(i));
            if (!selected) {
                m_bench.view.framePlates({&slot}); // the plate chosen is brought into view
            }
        }
        if (failed) {
            ImGui::PopStyleColor();
            if (ImGui::IsItemHovered()) {
                ImGui::SetTooltip("%s", slot.buildProblem.c_str());
            }
        }
        ImGui::SameLine();
        if (ImGui::SmallButton("Edit")) {
            makeCurrent = i;
        }
        ImGui::SameLine();
        if (ImGui::SmallButton("Delete")) {
            remove = i;
        }
        ImGui::PopID();
    }
    ImGui::EndChild();
    if (makeCurrent) {
        m_bench.recordEdit(EditKind::Edit, [&] { state.makeCurrent(*makeCurrent); });
        m_bench.report("plate " + std::to_string(*makeCurrent + 1) + " is the current plate again");
    } else if (remove) {
        m_bench.recordEdit(EditKind::Delete, [&] { state.removeKept(*remove); });
        m_bench.report("plate " + std::to_string(*remove + 1) + " deleted (Ctrl+Z brings it back)");
    }
}

} // namespace platefit
