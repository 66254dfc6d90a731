// What GLFW's callbacks report between two frames, kept for the next one: a
// file dropped, the key commands pressed, the left presses. ImGui 1.86 samples
// keys and buttons once per frame, so a press and release within one (slow,
// software-rendered) frame would be lost, and a double-click needs a frame that
// sees the button up between its presses: these are taken from the events.
// Also the crosshair cursor of pick mode.
#pragma once

#include <filesystem>
#include <optional>
#include <vector>

#include <glm/glm.hpp>

#include "app/window/detail/key_commands.h"

struct GLFWwindow;
struct GLFWcursor;

namespace platefit {

class WindowEvents {
public:
    struct Presses {
        int count = 0;        // left presses since the last frame
        bool doubled = false; // one of them was the second of a double-click
    };

    void dropped(const std::filesystem::path& path) { m_dropped = path; }
    // A key went down: its command (key_commands.h), if it has one, runs next frame.
    void keyPressed(int key, int mods);
    // The left button went down, at window coordinates and glfwGetTime seconds:
    // a second press soon after and close to the first is a double-click,
    // however the frames fall between them.
    void leftPressed(glm::vec2 position, double seconds);

    std::optional<std::filesystem::path> takeDropped();
    std::vector<KeyCommand> takeCommands();
    Presses takePresses();

private:
    struct Press {
        glm::vec2 at{0.0f};
        double seconds = -1e9;
    };

    std::optional<std::filesystem::path> m_dropped;
    std::vector<KeyCommand> m_commands;
    Press m_lastPress; // the press a next one would make a double-click with
    Presses m_presses;
};

// The crosshair over the 3D view in pick mode, ImGui's cursors elsewhere.
class PickCursor {
public:
    PickCursor();
    ~PickCursor();
    PickCursor(const PickCursor&) = delete;
    PickCursor& operator=(const PickCursor&) = delete;

    void update(GLFWwindow* window, bool crosshair);

private:
    GLFWcursor* m_cross;
};

} // namespace platefit
