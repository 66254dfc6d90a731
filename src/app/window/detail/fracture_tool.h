// The Fracture tool: fracture lines drawn on the bone a point at a time (in
// pick mode a click adds one, Backspace takes it back, Enter or a double-click
// ends the line), the list of the plan's lines, the second plate of a pair
// across a line, and the lines drawn over the 3D view. Every change is one
// undo step; a failure is a message in the status line.
#pragma once

#include <cstddef>
#include <optional>
#include <string>

#include <imgui.h>

#include "app/window/detail/key_commands.h"
#include "app/window/detail/view_input.h"
#include "app/window/detail/workbench.h"

namespace platefit {

class RecoveryTool;

// "fracture 2": a line as the messages name it.
std::string lineLabel(std::size_t index);

class FractureTool {
public:
    FractureTool(Workbench& bench, RecoveryTool& recovery) : m_bench(bench), m_recovery(recovery) {}

    bool on() const { return m_on; }
    // While on, in pick mode: a click adds a point; a double-click ends the line.
    bool press(const ViewInput& input);
    bool command(KeyCommand command);
    std::optional<std::string> hint(bool pickMode) const;

    // The toggle beside Pick and View (the tool turned off stops the line being drawn).
    void drawToggle(ImVec2 size);
    // Its rows in PLACEMENT: the lines' list, Add parallel plate.
    void drawPanel();
    // The lines in red over the 3D view (no depth test: seen through the bone, as markers are).
    void drawLines();

private:
    void addPoint(const glm::vec3& point);
    void endLine();     // Enter or a double-click
    void removePoint(); // Backspace
    void stopDrawing(); // the tool turned off
    void addParallelPlate();
    // The bone split along the line, or joined again (one undo step).
    void toggleSplit(std::size_t line);

    Workbench& m_bench;
    RecoveryTool& m_recovery;
    bool m_on = false; // clicks in pick mode add points to a fracture line
    std::optional<std::size_t> m_selected;
    float m_parallelOffset = kParallelOffsetMm; // Add parallel plate: how far along the line
    bool m_parallelTowardFirst = false;         // ... and toward which of its ends
};

} // namespace platefit
