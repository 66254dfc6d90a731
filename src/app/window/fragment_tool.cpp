// The Move fragments tool (see fragment_tool.h).
#include "app/window/detail/fragment_tool.h"

#include <algorithm>
#include <cstdio>
#include <new>

#include <imgui.h>

namespace platefit {

namespace {

constexpr float kRingReachPixels = 7.0f; // how near a ring a press grabs it

} // namespace

bool FragmentTool::available() const
{
    return m_bench.state.hasBone() && m_bench.state.fragments().size() >= 2;
}

void FragmentTool::setOn(bool on)
{
    if (!on && m_drag) {
        release();
    }
    m_on = on;
    m_hoveredRing = -1;
}

bool FragmentTool::leave()
{
    if (!on()) {
        return false;
    }
    setOn(false);
    m_bench.report("left Move fragments");
    return true;
}

std::optional<std::size_t> FragmentTool::selected() const
{
    if (!m_selected || !available() || *m_selected >= m_bench.state.fragments().size()) {
        return std::nullopt;
    }
    return m_selected;
}

void FragmentTool::select(std::optional<std::size_t> index) { m_selected = index; }

const FragmentTool::Shape* FragmentTool::shape() const
{
    const std::optional<std::size_t> index = selected();
    if (!index) {
        return nullptr;
    }
    const AppState& state = m_bench.state;
    if (m_shape && m_shape->surface == state.bone().surface && m_shape->index == *index) {
        return &*m_shape;
    }
    Shape shape;
    shape.surface = state.bone().surface;
    shape.index = *index;
    TriMesh piece = fragmentMesh(state.bone().mesh(), state.fragments()[*index]);
    // Its centre where the bone has it now (the pieces' centres are where they were found).
    shape.centre = glm::vec3(surfaceCentre(findFragments(piece)));
    for (const glm::vec3& p : piece.positions) {
        shape.reach = std::max(shape.reach, glm::length(p - shape.centre));
    }
    shape.mesh = std::make_shared<const TriMesh>(std::move(piece));
    m_shape = std::move(shape);
    return &*m_shape;
}

std::vector<HandleRing> FragmentTool::rings() const
{
    const Shape* selectedShape = on() ? shape() : nullptr;
    if (selectedShape == nullptr) {
        return {};
    }
    return handleRings(selectedShape->centre, selectedShape->reach);
}

void FragmentTool::hover(const ViewInput& input)
{
    m_hoveredRing = -1;
    if (on() && input.over && !m_drag) {
        m_hoveredRing = ringUnder(rings(), m_bench.view.camera(), m_bench.view.size(), input.pixel,
                                  kRingReachPixels * m_bench.view.pixelScale());
    }
}

bool FragmentTool::press(const ViewInput& input) { return ImGui::IsMouseClicked(0) && pressAt(input.pixel); }

bool FragmentTool::pressAt(glm::vec2 pixel)
{
    if (!on()) {
        return false;
    }
    const Camera& camera = m_bench.view.camera();
    const std::vector<HandleRing> shown = rings();
    const int ring =
        ringUnder(shown, camera, m_bench.view.size(), pixel, kRingReachPixels * m_bench.view.pixelScale());
    if (ring >= 0) {
        m_drag = Drag{ring, pixel, shown[static_cast<std::size_t>(ring)]};
    } else {
        const std::optional<SurfaceHit> hit = m_bench.pickAt(pixel);
        const int fragment = hit ? fragmentOfTriangle(m_bench.state.fragments(), hit->triangle) : -1;
        if (fragment < 0) {
            return false; // not on the bone: the view turns
        }
        select(static_cast<std::size_t>(fragment));
        m_drag = Drag{-1, pixel, HandleRing{shape()->centre}};
    }
    m_lastMouse = pixel;
    m_bench.history.begin(EditKind::Fragment, m_bench.state, EditHistory::Clock::now()); // one step per drag
    return true;
}

bool FragmentTool::dragTo(glm::vec2 pixel)
{
    const std::optional<std::size_t> index = selected();
    if (!m_drag || !index) {
        return false;
    }
    const Camera& camera = m_bench.view.camera();
    const glm::ivec2 size = m_bench.view.size();
    RigidMotion total;
    if (m_drag->ring < 0) {
        total.translation = viewPlaneShift(camera, size, m_drag->pivot.centre, m_drag->from, pixel);
    } else {
        total = ringTurn(camera, size, m_drag->pivot, m_drag->from, pixel);
    }
    if (total == m_drag->applied) {
        return false;
    }
    // The fragment goes from where the drag has put it to where the mouse puts it now.
    const RigidMotion step = then(inverse(m_drag->applied), total);
    Status moved = Done{};
    try {
        moved = m_bench.state.moveFragment(*index, step);
    } catch (const std::bad_alloc&) {
        moved = fail("not enough memory to move the fragment");
    }
    if (!moved) {
        m_bench.report(moved.error(), true);
        return false;
    }
    m_drag->applied = total;
    return true;
}

void FragmentTool::drag(const ViewInput& input)
{
    if (!m_drag) {
        return;
    }
    if (!ImGui::IsMouseDown(0)) {
        release();
        return;
    }
    // Once a frame at most, to where the mouse is now: a slow move never queues up.
    if (input.pixel != m_lastMouse && dragTo(input.pixel)) {
        m_bench.showBoneMesh(m_bench.state.bone().surface->sharedMesh());
    }
    m_lastMouse = input.pixel;
}

void FragmentTool::release()
{
    if (!m_drag) {
        return;
    }
    m_bench.history.end(m_bench.state);
    const RigidMotion applied = m_drag->applied;
    const glm::dvec3 pivot(m_drag->pivot.centre);
    m_drag.reset();
    if (!applied.isIdentity() && m_selected) {
        char said[120];
        std::snprintf(said, sizeof said, "fragment %zu moved %.1f mm, turned %.1f deg", *m_selected + 1,
                      shiftOf(applied, pivot), rotationDegrees(applied));
        m_bench.report(said);
    }
}

std::optional<std::string> FragmentTool::hint() const
{
    if (!on()) {
        return std::nullopt;
    }
    if (m_drag) {
        return m_drag->ring < 0 ? "Moving the fragment on the view plane: release to put it down"
                                : "Turning the fragment about its centre: release to put it down";
    }
    return "Move fragments: click a fragment to select it, drag it to move it, drag a ring to turn it; " +
           keyNames(KeyCommand::Cancel) + " leaves";
}

bool FragmentTool::findPlane()
{
    const bool known = m_bench.state.knownMirrorPlane().has_value();
    const auto plane = m_bench.state.mirrorPlane();
    if (!plane) {
        m_bench.report("no mirror plane: " + plane.error(), true);
        return false;
    }
    if (!known) {
        char said[160];
        std::snprintf(said, sizeof said,
                      "mirror plane found: through (%.1f, %.1f, %.1f), normal (%.3f, %.3f, %.3f)",
                      plane->point.x, plane->point.y, plane->point.z, plane->normal.x, plane->normal.y,
                      plane->normal.z);
        m_bench.report(said);
    }
    return true;
}

std::optional<MirrorPlane> FragmentTool::shownPlane() const
{
    return m_showPlane ? m_bench.state.knownMirrorPlane() : std::nullopt;
}

std::optional<MirrorPlane> FragmentTool::ghostPlane() const
{
    return m_showGhost ? m_bench.state.knownMirrorPlane() : std::nullopt;
}

void FragmentTool::drawToggles()
{
    bool moving = on();
    if (ImGui::Checkbox("Move on the bone", &moving)) {
        setOn(moving);
    }
    if (ImGui::IsItemHovered()) {
        ImGui::SetTooltip("Click a fragment in the view to select it; drag it to move it on the view\n"
                          "plane, or drag one of its rings to turn it about its centre.\n"
                          "Each drag is one undo step; %s leaves.",
                          keyNames(KeyCommand::Cancel).c_str());
    }
    if (moving) {
        ImGui::TextDisabled("Click a fragment, drag to move, rings turn");
    }
    // Shown checked only while there is a plane to show (a new bone has none yet).
    bool plane = shownPlane().has_value();
    if (ImGui::Checkbox("Show mirror plane", &plane)) {
        m_showPlane = plane && findPlane();
    }
    ImGui::SameLine();
    bool ghost = ghostPlane().has_value();
    if (ImGui::Checkbox("Mirrored bone", &ghost)) {
        m_showGhost = ghost && findPlane();
    }
    if (ImGui::IsItemHovered()) {
        ImGui::SetTooltip("The bone mirrored across its mid-sagittal plane, as a ghost:\n"
                          "where the healthy side says a fragment belongs");
    }
}

} // namespace platefit
