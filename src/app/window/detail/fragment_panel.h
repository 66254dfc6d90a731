// The FRAGMENTS section of the Controls panel, shown when the bone is in more
// than one piece: each fragment with how far it was moved, and for the one
// selected, a move typed in (turn about its centre, then shift), Align to
// mirror and Reset, each one undo step.
#pragma once

#include <optional>

#include <glm/glm.hpp>

#include "app/window/detail/workbench.h"

namespace platefit {

class FragmentPanel {
public:
    explicit FragmentPanel(Workbench& bench) : m_bench(bench) {}
    void draw();

private:
    // One undo step that moves the bone; the view shows the moved bone, and
    // what failed is said in red.
    template <class Move> void moveBone(const Move& move);

    Workbench& m_bench;
    std::optional<std::size_t> m_selected;
    glm::vec3 m_turnDeg{0.0f};
    glm::vec3 m_shiftMm{0.0f};
};

} // namespace platefit
