// The Fracture tool's actions and its mouse and keys (see fracture_tool.h).
#include "app/window/detail/fracture_tool.h"

#include <imgui.h>

#include "app/window/detail/recovery_tool.h"

namespace platefit {

std::string lineLabel(std::size_t index) { return "fracture " + std::to_string(index + 1); }

bool FractureTool::press(const ViewInput& input)
{
    if (!m_on || !input.pickMode) {
        return false;
    }
    if (input.doubled) {
        // Its first press added the line's last point, in an earlier frame or in this one.
        if (input.presses > 1) {
            if (auto point = m_bench.clickedPoint(input.pixel)) {
                addPoint(*point);
            }
        }
        endLine();
        return true;
    }
    if (!ImGui::IsMouseClicked(0)) {
        return false;
    }
    if (auto point = m_bench.clickedPoint(input.pixel)) {
        addPoint(*point);
    }
    return true;
}

bool FractureTool::command(KeyCommand command)
{
    if (!m_bench.state.drawnLine()) {
        return false;
    }
    switch (command) {
    case KeyCommand::Confirm: endLine(); return true;
    case KeyCommand::RemovePoint: removePoint(); return true;
    default: return false;
    }
}

std::optional<std::string> FractureTool::hint(bool pickMode) const
{
    if (!m_on || !pickMode) {
        return std::nullopt;
    }
    return "Fracture: click the bone to add a point, " + keyNames(KeyCommand::Confirm) +
           " or double-click ends the line, " + keyNames(KeyCommand::RemovePoint) + " removes a point";
}

void FractureTool::addPoint(const glm::vec3& point)
{
    Status done = Done{};
    m_bench.recordEdit(EditKind::FractureLine, [&] { done = m_bench.state.addFracturePoint(point); });
    if (!done) {
        m_bench.report(done.error(), true);
    }
}

void FractureTool::endLine()
{
    const std::optional<std::size_t> line = m_bench.state.drawnLine();
    Status ended = Done{};
    m_bench.recordEdit(EditKind::FractureLine, [&] { ended = m_bench.state.endFractureLine(); });
    if (!ended) {
        m_bench.report(ended.error(), true);
    } else {
        m_bench.report(lineLabel(*line) +
                       " ended; turn the Fracture tool off and Alt+click near it to place a plate across it");
    }
}

void FractureTool::stopDrawing()
{
    const std::optional<std::size_t> line = m_bench.state.drawnLine();
    AppState::StoppedLine stopped = AppState::StoppedLine::None;
    m_bench.recordEdit(EditKind::FractureLine, [&] { stopped = m_bench.state.stopDrawingLine(); });
    if (stopped == AppState::StoppedLine::Ended) {
        m_bench.report(lineLabel(*line) + " ended; Alt+click near it to place a plate across it");
    } else if (stopped == AppState::StoppedLine::Removed) {
        m_bench.report(lineLabel(*line) + " had one point only, and is removed (a line needs two)");
    }
}

void FractureTool::removePoint()
{
    bool removed = false;
    m_bench.recordEdit(EditKind::FractureLine, [&] { removed = m_bench.state.removeFracturePoint(); });
    if (!removed) {
        m_bench.report("no fracture line is being drawn");
    }
}

void FractureTool::addParallelPlate()
{
    const float offset = m_parallelTowardFirst ? -m_parallelOffset : m_parallelOffset;
    Status added = Done{};
    m_bench.recordEdit(EditKind::Parallel, [&] { added = m_bench.state.addParallelPlate(offset); });
    if (!added) {
        m_bench.report(added.error(), true);
    } else {
        m_bench.report("plate kept; the second plate of the pair is placed " +
                       std::to_string(int(m_parallelOffset)) + " mm along the line");
        m_recovery.writeAutosave(); // a kept plate is work worth keeping at once
    }
}

} // namespace platefit
