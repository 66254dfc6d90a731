// The mouse over the 3D view in one frame, as the tools see it: they are
// offered it in a fixed order and each says whether it took it.
#pragma once

#include <glm/glm.hpp>

namespace platefit {

struct ViewInput {
    glm::vec2 pixel{0.0f}; // in the 3D view's framebuffer pixels
    bool over = false;     // over the 3D view, not over a panel
    // Alt held or the Pick toggle on (never while a volume's threshold is chosen):
    // clicks land on the bone instead of turning the view.
    bool pickMode = false;
    int presses = 0;      // left presses since the last frame
    bool doubled = false; // one of them was the second of a double-click
};

} // namespace platefit
