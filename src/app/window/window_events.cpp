// The window's events between frames, and the pick cursor (see window_events.h).
#include "app/window/detail/window_events.h"

#include <utility>

#include <GLFW/glfw3.h>
#include <imgui.h>

namespace platefit {

void WindowEvents::keyPressed(int key, int mods)
{
    if (std::optional<KeyCommand> command = keyCommand(key, mods)) {
        m_commands.push_back(*command);
    }
}

void WindowEvents::leftPressed(glm::vec2 position, double seconds)
{
    // GNOME's double-click time (ImGui's 0.3 s is measured between frames), and ImGui's 6 px.
    constexpr double doubleClickSeconds = 0.4;
    constexpr float doubleClickPixels = 6.0f;
    const bool second = seconds - m_lastPress.seconds < doubleClickSeconds &&
                        glm::distance(position, m_lastPress.at) < doubleClickPixels;
    m_lastPress = second ? Press{} : Press{position, seconds}; // a third press starts anew
    ++m_presses.count;
    m_presses.doubled = m_presses.doubled || second;
}

std::optional<std::filesystem::path> WindowEvents::takeDropped()
{
    return std::exchange(m_dropped, std::nullopt);
}

std::vector<KeyCommand> WindowEvents::takeCommands() { return std::exchange(m_commands, {}); }

WindowEvents::Presses WindowEvents::takePresses() { return std::exchange(m_presses, {}); }

PickCursor::PickCursor() : m_cross(glfwCreateStandardCursor(GLFW_CROSSHAIR_CURSOR)) {}

PickCursor::~PickCursor() { glfwDestroyCursor(m_cross); }

void PickCursor::update(GLFWwindow* window, bool crosshair)
{
    ImGuiIO& io = ImGui::GetIO();
    if (crosshair) {
        io.ConfigFlags |= ImGuiConfigFlags_NoMouseCursorChange;
        glfwSetCursor(window, m_cross);
    } else if (io.ConfigFlags & ImGuiConfigFlags_NoMouseCursorChange) {
        io.ConfigFlags &= ~ImGuiConfigFlags_NoMouseCursorChange;
        glfwSetCursor(window, nullptr);
    }
}

} // namespace platefit
