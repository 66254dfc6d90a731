// Placement: the current plate on the bone. In pick mode (Alt held or the Pick
// toggle) a click sets its centre (across a fracture line near it), the wheel
// turns it, a green marker can be dragged over the bone (a straight plate's
// baseline markers, a shaped plate's arm ends); the PLATE MODEL (with Mirror, M), PLACEMENT and KEPT PLATES
// sections of the panel, and Keep plate (Ctrl+K). Every edit of the plan is one undo step.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include <imgui.h>

#include "app/window/detail/key_commands.h"
#include "app/window/detail/plate_groups.h"
#include "app/window/detail/view_input.h"
#include "app/window/detail/workbench.h"

namespace platefit {

class RecoveryTool;

class PlacementTool {
public:
    PlacementTool(Workbench& bench, RecoveryTool& recovery) : m_bench(bench), m_recovery(recovery) {}

    // Alt held or the Pick toggle on.
    bool picking() const;
    // Once a frame, before the presses: which marker is under the mouse (or being dragged).
    // The fracture tool, while on, takes the clicks a marker would.
    void hover(const ViewInput& input, bool fractureToolOn);
    // In pick mode, a left click starts dragging the marker under it or places the plate.
    bool press(const ViewInput& input);
    // While a marker is dragged it slides on the bone under the mouse; it ends with the button up.
    void drag(const ViewInput& input);
    bool dragging() const { return m_drag.has_value(); }
    // An undo or redo ends a drag going on (the history has closed its step).
    void stopDragging();
    // In pick mode or over a marker, the wheel turns a placed plate (Ctrl+wheel zooms): false otherwise.
    bool wheel(const ViewInput& input, float notches);
    bool command(KeyCommand command);
    std::optional<std::string> hint(bool pickMode) const;

    // The catalog's plates in their groups, and Mirror (plate_model_panel.cpp).
    void drawPlateModels();
    // The PLACEMENT section's first row: Pick and View (the Fracture tool's toggle
    // goes beside them, at the size returned).
    ImVec2 drawModeButtons();
    // The rest of the section: the wheel step, the angle, Keep plate, the centre.
    void drawPlacement();
    void drawKeptList();

    bool showPlate() const { return m_showPlate; }
    bool colourByGap() const { return m_colourByGap; }
    // The markers drawn (positions), and which of them is under the mouse (-1: none).
    struct Markers {
        std::vector<glm::vec3> points;
        int hovered = -1;
    };
    Markers markers() const;

private:
    // A marker that can be dragged: a straight plate's baseline sample (by the
    // key of its edit, AppState::markerKey) or a shaped plate's arm end hole.
    struct Handle {
        glm::vec3 point{0.0f};
        float s = 0.0f;
        int hole = -1; // -1: a baseline marker
    };
    // The markers drawn now, of whichever kind the current plate has.
    std::vector<Handle> handles() const;
    // Indices of the baseline samples drawn as markers: every sample when zoomed
    // in, every n-th (always the centre) when they would crowd each other.
    std::vector<std::size_t> visibleMarkers() const;
    int markerUnder(glm::vec2 pixel) const; // an index into handles(), -1: none
    // A click on the bone: the plate across a line within reach, or placed where clicked.
    void place(const glm::vec3& point);
    void keepPlate();
    void drawPlateList(const std::vector<PlateGroup>& groups);
    // At the end of the section's title: Mirror L/R, disabled for a plate with no mirror image.
    void drawMirrorButton();
    // The current plate for its mirror image (M): one undo step; the status line says when it has none.
    void mirrorPlate();

    Workbench& m_bench;
    RecoveryTool& m_recovery;
    bool m_pickToggle = false;
    float m_wheelStep = 5.0f;
    bool m_showPlate = true;
    bool m_colourByGap = true;    // plates gold to red by their gap to the bone, or plain gold
    std::optional<Handle> m_drag; // the marker being dragged
    std::string m_dragPlate;      // the plate it is dragged on
    glm::vec2 m_lastMouse{0.0f};
    int m_hoveredMarker = -1;         // an index into handles()
    float m_plateListHeight = 100.0f; // the plate list's height as last drawn (pixels)
};

} // namespace platefit
