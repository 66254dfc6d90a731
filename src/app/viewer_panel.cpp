// The Controls panel on the left. Every button calls into AppState or the
// camera; nothing here holds plan data of its own. Each edit is one undo step.
#include <algorithm>
#include <cstdio>

#include <imgui.h>
#include <imgui_stdlib.h>

#include "app/plate_icon.h"
#include "app/ui_colours.h"
#include "app/ui_section.h"
#include "app/viewer_app.h"

namespace platefit {
namespace {

enum class PathAction { None, Browse, Act };

// A path field, a browse button ("...") and an optional action button on one row.
PathAction pathField(const char* id, std::string* path, const char* hint, const char* action)
{
    ImGui::PushID(id);
    float browse = ImGui::GetFrameHeight() * 1.4f;
    float actionWidth = action ? 70.0f : 0.0f;
    float spacing = ImGui::GetStyle().ItemSpacing.x;
    ImGui::SetNextItemWidth(ImGui::GetContentRegionAvail().x - browse - spacing -
                            (action ? actionWidth + spacing : 0.0f));
    ImGui::InputTextWithHint("##path", hint, path);
    if (ImGui::IsItemHovered() && !path->empty()) {
        ImGui::SetTooltip("%s", path->c_str()); // the field shows only the start of a long path
    }
    PathAction result = PathAction::None;
    ImGui::SameLine();
    if (ImGui::Button("...", ImVec2(browse, 0))) {
        result = PathAction::Browse;
    }
    if (action) {
        ImGui::SameLine();
        if (ImGui::Button(action, ImVec2(actionWidth, 0))) {
            result = PathAction::Act;
        }
    }
    ImGui::PopID();
    return result;
}

} // namespace

void ViewerApp::drawControls()
{
    float scale = 1.0f / m_pixelScale;
    ImGui::SetNextWindowPos(ImVec2(0, 0));
    ImGui::SetNextWindowSize(ImVec2(m_view.x * scale, (m_view.y + m_view.w) * scale));
    ImGui::Begin("Controls", nullptr,
                 ImGuiWindowFlags_NoTitleBar | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoMove |
                     ImGuiWindowFlags_NoCollapse | ImGuiWindowFlags_NoBringToFrontOnFocus);
    ImGui::TextColored(goldColour, "platefit");
    ImGui::SameLine();
    ImGui::TextDisabled("miniplate planning");
    drawUndoButtons();
    drawPlateModels();
    drawPlacement();
    drawFractureTool();
    drawFit();
    drawKeptList();
    drawViewButtons();
    drawThreshold();
    drawFiles();
    ImGui::End();
}

void ViewerApp::drawPlateModels()
{
    section("PLATE MODEL");
    float longest = 0.0f;
    for (const PlateSpec& plate : m_catalog->plates()) {
        longest = std::max(longest, plate.overallLength());
    }
    ImDrawList* list = ImGui::GetWindowDrawList();
    ImU32 metal = ImGui::GetColorU32(goldColour);
    ImU32 background = ImGui::GetColorU32(ImGuiCol_WindowBg);
    for (const PlateSpec& plate : m_catalog->plates()) {
        bool chosen = m_state.current().planned.article == plate.article;
        if (ImGui::RadioButton(plate.article.c_str(), chosen)) {
            recordEdit(EditKind::PlateModel, [&] { m_state.setArticle(plate.article); });
        }
        ImGui::SameLine(92.0f);
        ImVec2 at = ImGui::GetCursorScreenPos();
        ImVec2 iconSize(120.0f, ImGui::GetFrameHeight());
        drawPlateIcon(list, at, iconSize, plate, longest, metal, background);
        ImGui::Dummy(iconSize);
        if (ImGui::IsItemHovered()) {
            ImGui::SetTooltip("%s", plate.description.c_str());
        }
        ImGui::SameLine();
        ImGui::Text("%d holes  %.0f mm", plate.holes(), plate.overallLength());
    }
}

void ViewerApp::drawPlacement()
{
    section("PLACEMENT");
    const float spacing = ImGui::GetStyle().ItemSpacing.x;
    float half = (ImGui::GetContentRegionAvail().x - spacing) * 0.5f;
    float third = (ImGui::GetContentRegionAvail().x - 2.0f * spacing) / 3.0f;
    bool altHeld = ImGui::GetIO().KeyAlt;
    if (toggleButton("Pick", m_pickToggle || altHeld, ImVec2(third, 0))) {
        m_pickToggle = true;
    }
    ImGui::SameLine();
    if (toggleButton("View", !m_pickToggle && !altHeld, ImVec2(third, 0))) {
        m_pickToggle = false;
    }
    ImGui::SameLine();
    if (toggleButton("Fracture", m_fractureTool, ImVec2(third, 0))) {
        if (m_fractureTool) {
            stopDrawingLine();
        }
        m_fractureTool = !m_fractureTool;
    }
    if (ImGui::IsItemHovered()) {
        ImGui::SetTooltip("Fracture tool: Alt+click draws a fracture line on the bone.\n"
                          "Off, an Alt+click near a line places the plate across it.");
    }
    ImGui::SetNextItemWidth(half);
    ImGui::InputFloat("Wheel step", &m_wheelStep, 1.0f, 5.0f, "%.1f deg");
    m_wheelStep = std::clamp(m_wheelStep, 0.1f, 90.0f);

    const PlateSlot& current = m_state.current();
    if (current.placed) {
        float angle = m_state.angle();
        ImGui::SetNextItemWidth(half);
        const bool changed = ImGui::DragFloat("Angle", &angle, 0.5f, 0.0f, 0.0f, "%.1f deg");
        // One undo step per drag of the field: it begins before the plan changes.
        if (ImGui::IsItemActivated() || (changed && !m_history.open())) {
            m_history.begin(EditKind::Turn, m_state, EditHistory::Clock::now());
        }
        if (changed) {
            m_state.setAngle(angle);
        }
        if (ImGui::IsItemDeactivated()) {
            m_history.end(m_state);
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
        ImGui::SetTooltip("Ctrl+K");
    }
    ImGui::EndDisabled();
    ImGui::SameLine();
    ImGui::BeginDisabled(current.planned.markers.empty());
    if (ImGui::Button("Reset markers", ImVec2(half, 0))) {
        recordEdit(EditKind::ResetMarkers, [&] { m_state.resetMarkers(); });
    }
    ImGui::EndDisabled();

    if (!current.placed) {
        ImGui::TextDisabled("Alt+click on the bone to place the plate");
        return;
    }
    const glm::vec3& c = current.geometry.placement.center;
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

void ViewerApp::drawKeptList()
{
    const auto& kept = m_state.kept();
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
        const PlateSpec* spec = m_catalog->find(kept[i].planned.article);
        const PlateSlot& slot = kept[i];
        bool failed = slot.builtRevision == slot.revision && !slot.implant;
        const char* state = slot.implant ? "" : failed ? "  (not built)" : "  (building)";
        char label[96];
        std::snprintf(label, sizeof label, "%zu   %s   %.0f mm%s", i + 1, slot.planned.article.c_str(),
                      spec ? spec->overallLength() : 0.0f, state);
        if (failed) {
            ImGui::PushStyleColor(ImGuiCol_Text, errorColour);
        }
        drawVerdictDot(slot);
        ImGui::SameLine();
        float buttons = 110.0f;
        bool selected = m_state.selected() == i;
        if (ImGui::Selectable(label, selected, 0, ImVec2(ImGui::GetContentRegionAvail().x - buttons, 0))) {
            m_state.select(selected ? std::nullopt : std::optional<std::size_t>(i));
            if (!selected) {
                framePlates({&slot}); // the plate chosen is brought into view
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
        recordEdit(EditKind::Edit, [&] { m_state.makeCurrent(*makeCurrent); });
        report("plate " + std::to_string(*makeCurrent + 1) + " is the current plate again");
    } else if (remove) {
        recordEdit(EditKind::Delete, [&] { m_state.removeKept(*remove); });
        report("plate " + std::to_string(*remove + 1) + " deleted (Ctrl+Z brings it back)");
    }
}

void ViewerApp::drawViewButtons()
{
    section("VIEW");
    ImGuiStyle& style = ImGui::GetStyle();
    float width = ImGui::GetContentRegionAvail().x;
    float third = (width - 2.0f * style.ItemSpacing.x) / 3.0f;
    float half = (width - style.ItemSpacing.x) * 0.5f;
    if (ImGui::Button("View all", ImVec2(third, 0))) {
        viewAll();
    }
    if (ImGui::IsItemHovered()) {
        ImGui::SetTooltip("Home");
    }
    ImGui::SameLine();
    ImGui::BeginDisabled(!m_state.current().placed);
    if (ImGui::Button("Frame plate", ImVec2(third, 0))) {
        frameCurrentPlate();
    }
    if (ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled)) {
        ImGui::SetTooltip("F: the current plate fills the view (click a kept plate to frame it)");
    }
    ImGui::EndDisabled();
    ImGui::SameLine();
    if (ImGui::Button("Opposite", ImVec2(third, 0))) {
        m_camera.opposite();
    }
    if (ImGui::Button("Axial", ImVec2(third, 0))) {
        applyView(StartView::Superior);
    }
    ImGui::SameLine();
    if (ImGui::Button("Sagittal", ImVec2(third, 0))) {
        applyView(StartView::Left);
    }
    ImGui::SameLine();
    if (ImGui::Button("Coronal", ImVec2(third, 0))) {
        applyView(StartView::Anterior);
    }
    // Drag fields that turn the camera by how far they are dragged.
    float rotateX = 0.0f, rotateY = 0.0f;
    ImGui::SetNextItemWidth(half);
    if (ImGui::DragFloat("Rotate X", &rotateX, 0.5f, 0.0f, 0.0f, "<  drag  >")) {
        m_camera.rotateX(rotateX);
    }
    ImGui::SetNextItemWidth(half);
    if (ImGui::DragFloat("Rotate Y", &rotateY, 0.5f, 0.0f, 0.0f, "<  drag  >")) {
        m_camera.rotateY(rotateY);
    }
    float zoom = m_frameDistance / std::max(1e-3f, m_camera.distance());
    ImGui::SetNextItemWidth(half);
    if (ImGui::SliderFloat("Zoom", &zoom, 0.25f, 16.0f, "%.2fx", ImGuiSliderFlags_Logarithmic)) {
        m_camera.setDistance(m_frameDistance / zoom);
    }
}

void ViewerApp::drawThreshold()
{
    const Bone& bone = m_state.bone();
    // While another volume's threshold is being chosen, one surface request at a
    // time: a change here would replace that choice's surfaces.
    if (!m_state.hasBone() || !bone.volume || m_threshold.choice()) {
        return;
    }
    section("BONE THRESHOLD");
    m_threshold.drawBoneSlider(bone);
    ImGui::SameLine();
    ImGui::TextDisabled("plates stay");
}

void ViewerApp::drawFiles()
{
    section("FILES");
    ImGuiStyle& style = ImGui::GetStyle();
    float half = (ImGui::GetContentRegionAvail().x - style.ItemSpacing.x) * 0.5f;
    switch (pathField("open", &m_openPath, "bone surface, CT volume or plan", "Open")) {
    case PathAction::Browse: browseToOpen(); break;
    case PathAction::Act:
        if (Status s = openAny(m_openPath); !s) {
            report(s.error(), true);
        }
        break;
    case PathAction::None: break;
    }
    ImGui::Checkbox("RAS surface", &m_rasSurface);
    if (ImGui::IsItemHovered()) {
        ImGui::SetTooltip("Surface files opened are in RAS (+x right, +y anterior), as older 3D Slicer\n"
                          "exports are: mirrored in x and y into LPS. Volumes and plans say their own.");
    }
    switch (pathField("export", &m_exportPath, "plates STL file", "Export")) {
    case PathAction::Browse:
        m_browseFor = Browse::Export;
        m_browser.open(m_exportPath, "Export plates to", true);
        break;
    case PathAction::Act: exportPlates(); break;
    case PathAction::None: break;
    }
    ImGui::Checkbox("Separate files", &m_separateFiles);
    ImGui::SameLine();
    ImGui::TextDisabled("  Ctrl+E exports");
    if (pathField("plan", &m_planPath, "plan JSON file", nullptr) == PathAction::Browse) {
        m_browseFor = Browse::SavePlan;
        m_browser.open(m_planPath, "Save the plan as", true);
    }
    if (ImGui::Button("Save plan", ImVec2(half, 0))) {
        savePlan();
    }
    ImGui::SameLine();
    if (ImGui::Button("Open plan", ImVec2(half, 0))) {
        if (Status s = openAny(m_planPath); !s) {
            report(s.error(), true);
        }
    }
}

} // namespace platefit
