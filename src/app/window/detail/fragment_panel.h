// The FRAGMENTS section of the Controls panel, shown when the bone is in more
// than one piece: each fragment with how far it was moved (the one selected in
// the list is the Move fragments tool's, selected by a click in the view too),
// the tool's toggles, and for the one selected, a move typed in (turn about
// its centre, then shift), Align to mirror and Reset, each one undo step.
#pragma once

#include <glm/glm.hpp>

#include "app/window/detail/fragment_tool.h"
#include "app/window/detail/workbench.h"

namespace platefit {

class FragmentPanel {
public:
    FragmentPanel(Workbench& bench, FragmentTool& tool) : m_bench(bench), m_tool(tool) {}
    void draw();

private:
    // One undo step that moves the bone; the view shows the moved bone, and
    // what failed is said in red.
    template <class Move> void moveBone(const Move& move);

    Workbench& m_bench;
    FragmentTool& m_tool;
    glm::vec3 m_turnDeg{0.0f};
    glm::vec3 m_shiftMm{0.0f};
};

} // namespace platefit
