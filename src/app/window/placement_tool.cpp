// The current plate's placement by the mouse: picks, the wheel, dragged
// markers (see placement_tool.h). Picks land on the outer surface
// (Workbench::pickOuterAt: in a gap, at the level of the bone around it, never
// on bone seen through it).
#include "app/window/detail/placement_tool.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <imgui.h>

#include "app/window/detail/fracture_tool.h"
#include "app/window/detail/recovery_tool.h"

namespace platefit {

bool PlacementTool::picking() const { return m_pickToggle || ImGui::GetIO().KeyAlt; }

std::vector<std::size_t> PlacementTool::visibleMarkers() const
{
    const PlateSlot& current = m_bench.state.current();
    const auto& samples = current.geometry.baseline.samples;
    std::vector<std::size_t> shown;
    const PlateSpec* spec = m_bench.state.currentSpec();
    if (!current.placed || samples.empty() || spec == nullptr || !spec->straight()) {
        return shown;
    }
    const Camera& camera = m_bench.view.camera();
    glm::ivec2 viewport = m_bench.view.size();
    glm::vec2 first(camera.project(samples.front().p, viewport));
    glm::vec2 last(camera.project(samples.back().p, viewport));
    float length = std::max(samples.back().s - samples.front().s, 1e-3f);
    float pixelsPerMm = glm::length(last - first) / length; // foreshortened: errs toward fewer markers
    float spacing = std::max(current.planned.accuracy, 1e-3f);
    float minimumGap = 12.0f * m_bench.view.pixelScale(); // pixels between neighbouring markers
    int stride =
        std::max(1, static_cast<int>(std::ceil(minimumGap / std::max(pixelsPerMm * spacing, 1e-3f))));
    for (std::size_t i = 0; i < samples.size(); ++i) {
        long step = std::lround(samples[i].s / spacing);
        if (step % stride == 0) {
            shown.push_back(i);
        }
    }
    // An edited marker's sample has its traced arc length, off the stride: it
    // is drawn anyway, or the dot being dragged would not be the one shown.
    for (std::size_t i : m_bench.state.editedSamples()) {
        if (std::find(shown.begin(), shown.end(), i) == shown.end()) {
            shown.push_back(i);
        }
    }
    return shown;
}

std::vector<PlacementTool::Handle> PlacementTool::handles() const
{
    std::vector<Handle> shown;
    const auto& samples = m_bench.state.current().geometry.baseline.samples;
    for (std::size_t i : visibleMarkers()) {
        shown.push_back({samples[i].p, m_bench.state.markerKey(i)});
    }
    for (const ArmMarker& arm : m_bench.state.armMarkers()) {
        shown.push_back({arm.position, 0.0f, arm.hole});
    }
    return shown;
}

int PlacementTool::markerUnder(glm::vec2 pixel) const
{
    if (!m_bench.state.current().placed) {
        return -1;
    }
    float reach = 9.0f * m_bench.view.pixelScale();
    float best = reach * reach;
    int found = -1;
    const std::vector<Handle> shown = handles();
    for (std::size_t i = 0; i < shown.size(); ++i) {
        glm::vec3 p = m_bench.view.camera().project(shown[i].point, m_bench.view.size());
        glm::vec2 d = glm::vec2(p) - pixel;
        if (p.z >= 0.0f && p.z <= 1.0f && glm::dot(d, d) < best) {
            best = glm::dot(d, d);
            found = static_cast<int>(i);
        }
    }
    return found;
}

PlacementTool::Markers PlacementTool::markers() const
{
    Markers markers;
    for (const Handle& handle : handles()) {
        markers.points.push_back(handle.point);
    }
    markers.hovered = m_hoveredMarker < static_cast<int>(markers.points.size()) ? m_hoveredMarker : -1;
    return markers;
}

void PlacementTool::hover(const ViewInput& input, bool fractureToolOn)
{
    if (m_drag) {
        // The dragged marker, wherever the rebuilt path put it among the markers drawn.
        const std::vector<Handle> shown = handles();
        const auto same = std::find_if(shown.begin(), shown.end(), [&](const Handle& h) {
            return h.hole == m_drag->hole && (h.hole >= 0 || std::abs(h.s - m_drag->s) < 1e-3f);
        });
        m_hoveredMarker = same == shown.end() ? -1 : static_cast<int>(same - shown.begin());
    } else {
        m_hoveredMarker = input.over && input.pickMode && !fractureToolOn ? markerUnder(input.pixel) : -1;
    }
}

bool PlacementTool::press(const ViewInput& input)
{
    if (!input.pickMode || !ImGui::IsMouseClicked(0)) {
        return false;
    }
    const std::vector<Handle> shown = handles();
    if (m_hoveredMarker >= 0 && m_hoveredMarker < static_cast<int>(shown.size())) {
        m_drag = shown[static_cast<std::size_t>(m_hoveredMarker)];
        m_dragPlate = m_bench.state.current().planned.id;
        m_lastMouse = input.pixel;
        m_bench.history.begin(EditKind::MarkerDrag, m_bench.state,
                              EditHistory::Clock::now()); // one step per drag
    } else if (auto point = m_bench.clickedPoint(input.pixel)) {
        place(*point);
    }
    return true;
}

void PlacementTool::drag(const ViewInput& input)
{
    if (!m_drag) {
        return;
    }
    // The plate changed under the drag (M mirrors an L plate): its markers are gone.
    if (!ImGui::IsMouseDown(0) || m_bench.state.current().planned.id != m_dragPlate) {
        m_bench.history.end(m_bench.state);
        m_drag.reset();
    } else if (input.pixel != m_lastMouse) {
        // A marker slides on the bone: over a gap, or where no outer surface is, it waits
        // where it was (the path spans the gap; bone seen through it is not under the plate).
        if (auto hit = m_bench.pickOuterAt(input.pixel); hit && !hit->inGap) {
            // The baseline re-forms this frame, a shaped plate's shell on the worker.
            if (m_drag->hole >= 0) {
                m_bench.state.moveArmMarker(m_drag->hole, hit->point);
            } else {
                m_bench.state.moveMarker(m_drag->s, hit->point);
            }
        }
    }
    m_lastMouse = input.pixel;
}

void PlacementTool::stopDragging()
{
    m_drag.reset();
    m_hoveredMarker = -1;
}

bool PlacementTool::wheel(const ViewInput& input, float notches)
{
    bool aiming = input.pickMode || markerUnder(input.pixel) >= 0;
    if (ImGui::GetIO().KeyCtrl || !aiming || !m_bench.state.current().placed) {
        return false;
    }
    // A burst of notches is one undo step (EditHistory::burst); the baseline follows in this frame.
    m_bench.recordEdit(EditKind::Turn, [&] { m_bench.state.turn(notches * m_wheelStep); });
    return true;
}

void PlacementTool::place(const glm::vec3& point)
{
    AppState& state = m_bench.state;
    Status done = Done{};
    if (const std::optional<std::size_t> line = state.fractureNear(point)) {
        m_bench.recordEdit(EditKind::Place, [&] { done = state.placeAcross(*line, point); });
        if (done) {
            m_bench.report("plate placed across " + lineLabel(*line) + "; the wheel turns it");
        }
    } else {
        m_bench.recordEdit(EditKind::Place, [&] { done = state.placeAt(point); });
    }
    if (!done) {
        m_bench.report(done.error(), true);
    }
}

void PlacementTool::keepPlate()
{
    bool kept = false;
    m_bench.recordEdit(EditKind::Keep, [&] { kept = m_bench.state.keep(); });
    if (kept) {
        m_bench.report("plate kept; place the next one (Alt+click)");
        m_recovery.writeAutosave(); // a kept plate is work worth keeping at once
    }
}

bool PlacementTool::command(KeyCommand command)
{
    switch (command) {
    case KeyCommand::KeepPlate: keepPlate(); return true;
    case KeyCommand::MirrorPlate: mirrorPlate(); return true;
    default: return false;
    }
}

std::optional<std::string> PlacementTool::hint(bool pickMode) const
{
    if (m_drag) {
        return m_drag->hole >= 0 ? "Dragging an arm's end over the bone"
                                 : "Dragging a baseline marker over the bone";
    }
    if (!pickMode) {
        return std::nullopt;
    }
    char text[160];
    std::snprintf(text, sizeof text, "Pick: click the bone to set the centre, wheel turns %.1f deg%s",
                  m_wheelStep, handles().empty() ? "" : ", drag a green marker");
    return text;
}

} // namespace platefit
