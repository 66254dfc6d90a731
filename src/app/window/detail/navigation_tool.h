// Navigation: the camera in the 3D view. Left drag orbits (a trackball),
// Shift+left or middle drag pans, the wheel zooms toward the bone under the
// cursor, a double-click centres the orbit on it; the VIEW section's buttons
// and fields, View all (Home) and Frame plate (F).
#pragma once

#include <string>

#include "app/window/detail/key_commands.h"
#include "app/window/detail/view_input.h"
#include "app/window/detail/workbench.h"

namespace platefit {

class NavigationTool {
public:
    explicit NavigationTool(Workbench& bench) : m_bench(bench) {}

    // A double-click (out of pick mode) centres the orbit; a left or middle press starts a drag.
    bool press(const ViewInput& input);
    // While a drag lasts: the camera follows the mouse; it ends when its button is up.
    void drag(const ViewInput& input);
    bool dragging() const { return m_drag != Drag::None; }
    // The wheel zooms toward the bone under the cursor (or the point at the pivot's depth beside it).
    void wheel(const ViewInput& input, float notches);
    bool command(KeyCommand command);
    std::string hint() const;
    void drawViewButtons();

private:
    enum class Drag { None, Orbit, Pan };

    Workbench& m_bench;
    Drag m_drag = Drag::None;
    int m_dragButton = 0; // the ImGui mouse button holding the drag
    glm::vec2 m_lastMouse{0.0f};
};

} // namespace platefit
