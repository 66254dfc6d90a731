// The camera in the 3D view (see navigation_tool.h).
#include "app/window/detail/navigation_tool.h"

#include <algorithm>
#include <cmath>

#include <imgui.h>

#include "app/window/detail/ui_section.h"

namespace platefit {

bool NavigationTool::press(const ViewInput& input)
{
    if (ImGui::IsMouseDoubleClicked(0) && !input.pickMode) {
        if (auto hit = m_bench.pickAt(input.pixel)) {
            m_bench.view.camera().setPivot(hit->point);
            m_bench.report("orbit centred on the bone under the mouse");
        }
        return true;
    }
    if (ImGui::IsMouseClicked(0) || ImGui::IsMouseClicked(2)) {
        m_dragButton = ImGui::IsMouseClicked(0) ? 0 : 2;
        m_drag = m_dragButton == 2 || ImGui::GetIO().KeyShift ? Drag::Pan : Drag::Orbit;
        m_lastMouse = input.pixel;
        return true;
    }
    return false;
}

void NavigationTool::drag(const ViewInput& input)
{
    if (m_drag == Drag::None) {
        return;
    }
    if (!ImGui::IsMouseDown(m_dragButton)) {
        m_drag = Drag::None;
    } else if (input.pixel != m_lastMouse) {
        Camera& camera = m_bench.view.camera();
        if (m_drag == Drag::Orbit) {
            camera.orbit(m_lastMouse, input.pixel, m_bench.view.size());
        } else {
            camera.pan(m_lastMouse, input.pixel, m_bench.view.size());
        }
    }
    m_lastMouse = input.pixel;
}

void NavigationTool::wheel(const ViewInput& input, float notches)
{
    // Toward the bone under the cursor (or the point at the pivot's depth beside it): it stays put.
    Camera& camera = m_bench.view.camera();
    auto hit = m_bench.pickAt(input.pixel);
    camera.zoomToward(hit ? hit->point : camera.pointAtPivotDepth(input.pixel, m_bench.view.size()),
                      std::pow(1.15f, notches));
}

bool NavigationTool::command(KeyCommand command)
{
    switch (command) {
    case KeyCommand::FramePlate: m_bench.frameCurrentPlate(); return true;
    case KeyCommand::ViewAll: m_bench.viewAll(); return true;
    default: return false;
    }
}

std::string NavigationTool::hint() const
{
    return "View: drag orbits, Shift/middle drag pans, wheel zooms, double-click centres, Alt picks";
}

void NavigationTool::drawViewButtons()
{
    section("VIEW");
    Camera& camera = m_bench.view.camera();
    ImGuiStyle& style = ImGui::GetStyle();
    float width = ImGui::GetContentRegionAvail().x;
    float third = (width - 2.0f * style.ItemSpacing.x) / 3.0f;
    float half = (width - style.ItemSpacing.x) * 0.5f;
    if (ImGui::Button("View all", ImVec2(third, 0))) {
        m_bench.viewAll();
    }
    if (ImGui::IsItemHovered()) {
        ImGui::SetTooltip("%s", keyNames(KeyCommand::ViewAll).c_str());
    }
    ImGui::SameLine();
    ImGui::BeginDisabled(!m_bench.state.current().placed);
    if (ImGui::Button("Frame plate", ImVec2(third, 0))) {
        m_bench.frameCurrentPlate();
    }
    if (ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled)) {
        ImGui::SetTooltip("%s: the current plate fills the view (click a kept plate to frame it)",
                          keyNames(KeyCommand::FramePlate).c_str());
    }
    ImGui::EndDisabled();
    ImGui::SameLine();
    if (ImGui::Button("Opposite", ImVec2(third, 0))) {
        camera.opposite();
    }
    if (ImGui::Button("Axial", ImVec2(third, 0))) {
        m_bench.applyView(StartView::Superior);
    }
    ImGui::SameLine();
    if (ImGui::Button("Sagittal", ImVec2(third, 0))) {
        m_bench.applyView(StartView::Left);
    }
    ImGui::SameLine();
    if (ImGui::Button("Coronal", ImVec2(third, 0))) {
        m_bench.applyView(StartView::Anterior);
    }
    // Drag fields that turn the camera by how far they are dragged.
    float rotateX = 0.0f, rotateY = 0.0f;
    ImGui::SetNextItemWidth(half);
    if (ImGui::DragFloat("Rotate X", &rotateX, 0.5f, 0.0f, 0.0f, "<  drag  >")) {
        camera.rotateX(rotateX);
    }
    ImGui::SetNextItemWidth(half);
    if (ImGui::DragFloat("Rotate Y", &rotateY, 0.5f, 0.0f, 0.0f, "<  drag  >")) {
        camera.rotateY(rotateY);
    }
    const float frameDistance = m_bench.view.frameDistance();
    float zoom = frameDistance / std::max(1e-3f, camera.distance());
    ImGui::SetNextItemWidth(half);
    if (ImGui::SliderFloat("Zoom", &zoom, 0.25f, 16.0f, "%.2fx", ImGuiSliderFlags_Logarithmic)) {
        camera.setDistance(frameDistance / zoom);
    }
}

} // namespace platefit
