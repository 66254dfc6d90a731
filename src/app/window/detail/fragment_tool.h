// The Move fragments tool, entered from the FRAGMENTS section and left with
// Esc (or its toggle): a click on the bone selects the fragment under it
// (tinted, and selected in the section's list); a drag on a fragment moves it
// on the view plane, a drag on one of the selected fragment's rings turns it
// about that axis through its centre. The move is applied while dragging, at
// most once a frame with the mouse where it is then, and the drag is one undo
// step. The section's toggles show the mirror plane and the mirrored bone (a
// ghost), finding the plane when it is not known yet.
#pragma once

#include <cstddef>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "app/window/detail/fragment_handle.h"
#include "app/window/detail/key_commands.h"
#include "app/window/detail/view_input.h"
#include "app/window/detail/workbench.h"

namespace platefit {

class FragmentTool {
public:
    explicit FragmentTool(Workbench& bench) : m_bench(bench) {}

    // The tool works on a bone of two fragments or more.
    bool available() const;
    bool on() const { return m_on && available(); }
    // Turned off, a drag going on ends (its step kept).
    void setOn(bool on);
    // Esc: the tool is left; false when it was not on.
    bool leave();

    // The fragment selected (into AppState::fragments()); none when the bone has no such fragment.
    std::optional<std::size_t> selected() const;
    void select(std::optional<std::size_t> index);

    // The selected fragment as the bone has it now: its own mesh, its centre
    // (the pivot of its turns) and its farthest point from it; none when none is selected.
    struct Shape {
        std::shared_ptr<const Surface> surface; // the bone's surface it was taken from
        std::size_t index = 0;
        std::shared_ptr<const TriMesh> mesh;
        glm::vec3 centre{0.0f};
        float reach = 0.0f; // mm
    };
    const Shape* shape() const;
    // The handle drawn about the selected fragment while the tool is on, and the ring under the mouse.
    std::vector<HandleRing> rings() const;
    int hoveredRing() const { return m_drag ? m_drag->ring : m_hoveredRing; }

    // The window's side: once a frame, the ring under the mouse; a left click
    // (pressAt); while the button is held, dragTo, and release when it is up.
    void hover(const ViewInput& input);
    bool press(const ViewInput& input);
    void drag(const ViewInput& input);
    bool dragging() const { return m_drag.has_value(); }
    // An undo or redo ends a drag going on (the history has closed its step).
    void stopDragging() { m_drag.reset(); }
    std::optional<std::string> hint() const;

    // The same without a window (the tests drive these). A press on a ring of
    // the selected fragment starts turning it; on a fragment, selects it and
    // starts shifting it; elsewhere it is not taken (false). An undo step opens.
    bool pressAt(glm::vec2 pixel);
    // The fragment follows the mouse; true when the bone moved.
    bool dragTo(glm::vec2 pixel);
    // The drag ends, its undo step closed.
    void release();

    // The FRAGMENTS section's toggles: the tool, the mirror plane, the ghost.
    void drawToggles();
    // The mirror plane to draw, and the plane to mirror the bone across for
    // the ghost: none when not asked for or not found (for this bone).
    std::optional<MirrorPlane> shownPlane() const;
    std::optional<MirrorPlane> ghostPlane() const;

private:
    struct Drag {
        int ring = -1; // -1: a shift on the view plane
        glm::vec2 from{0.0f};
        HandleRing pivot;      // the ring turned about (for a shift: its centre only)
        RigidMotion applied{}; // what the drag has moved the fragment by so far
    };
    // The mirror plane found when it is not known yet; false, said in red, when it cannot be.
    bool findPlane();

    Workbench& m_bench;
    bool m_on = false;
    std::optional<std::size_t> m_selected;
    std::optional<Drag> m_drag;
    glm::vec2 m_lastMouse{0.0f};
    int m_hoveredRing = -1;
    bool m_showPlane = false;
    bool m_showGhost = false;
    mutable std::optional<Shape> m_shape; // shape()'s, for the surface and the index it names
};

} // namespace platefit
