// The window's events to the tools, in a fixed order: the first that takes
// one ends its way. The keys' commands come from the key table; the mouse over
// the 3D view goes to the Move fragments tool (while on), the fracture tool,
// then placement, then navigation (pick mode decides between the fracture
// tool and placement, and the last), the wheel to placement (to turn the
// plate) and else to navigation (to zoom).
#include <utility>

#include <imgui.h>

#include "app/window/detail/viewer_app.h"

namespace platefit {

bool ViewerApp::pickMode() const { return !m_threshold.choice() && m_placement.picking(); }

std::string ViewerApp::mouseHint() const
{
    if (!m_bench.state.hasBone()) {
        return "Open a bone surface to begin";
    }
    const bool picking = pickMode();
    if (std::optional<std::string> hint = m_fragmentTool.hint()) {
        return *hint;
    }
    if (std::optional<std::string> hint = m_fracture.hint(picking)) {
        return *hint;
    }
    if (std::optional<std::string> hint = m_placement.hint(picking)) {
        return *hint;
    }
    return m_navigation.hint();
}

void ViewerApp::handleKeys()
{
    const std::vector<KeyCommand> commands = m_events.takeCommands();
    // Ctrl+E, Ctrl+S, Enter, F... belong to the text field being edited; a prompt's buttons answer it.
    if (ImGui::GetIO().WantTextInput || m_files.asking() || m_recovery.offering()) {
        return;
    }
    for (KeyCommand command : commands) {
        switch (command) {
        case KeyCommand::Confirm:
            if (m_threshold.choice()) {
                acceptVolumeChoice(); // a CT volume's threshold window
            } else {
                m_fracture.command(command);
            }
            break;
        case KeyCommand::Cancel:
            if (m_threshold.choice()) {
                cancelVolumeChoice();
            } else {
                m_fragmentTool.leave();
            }
            break;
        case KeyCommand::Undo: travel(true); break;
        case KeyCommand::Redo: travel(false); break;
        default:
            // The tools that have keys of their own, each taking those it knows.
            m_fracture.command(command) || m_placement.command(command) || m_fit.command(command) ||
                m_navigation.command(command) || m_files.command(command);
            break;
        }
    }
}

void ViewerApp::handleViewInput()
{
    const WindowEvents::Presses presses = m_events.takePresses();
    ImGuiIO& io = ImGui::GetIO();
    ViewInput input;
    input.pixel = m_bench.view.pixelOf(glm::vec2(io.MousePos.x, io.MousePos.y));
    input.over = m_bench.view.contains(input.pixel) && !io.WantCaptureMouse;
    input.pickMode = pickMode();
    input.presses = presses.count;
    input.doubled = presses.doubled;
    m_cursor.update(m_window, input.over && (input.pickMode || m_fragmentTool.on()));
    if (!m_bench.state.hasBone()) {
        return;
    }
    m_placement.hover(input, m_fracture.on());
    m_fragmentTool.hover(input);
    if (input.over && !m_navigation.dragging() && !m_placement.dragging() && !m_fragmentTool.dragging()) {
        m_fragmentTool.press(input) || m_fracture.press(input) || m_placement.press(input) ||
            m_navigation.press(input);
    }
    m_navigation.drag(input);
    m_placement.drag(input);
    m_fragmentTool.drag(input);
    if (input.over && io.MouseWheel != 0.0f && !m_placement.wheel(input, io.MouseWheel)) {
        m_navigation.wheel(input, io.MouseWheel);
    }
}

} // namespace platefit
