// The plan's fracture lines as the viewer draws them (a point at a time, the
// last one taken back, a line ended or deleted), and plates placed across them:
// one on the line where it was clicked, and the second plate of a pair.
#include <string>
#include <utility>

#include "app/model/app_state.h"

#include "core/limits.h"
#include "planning/fracture/fracture_plates.h"
#include "planning/fracture/planned_bone.h"

namespace platefit {

namespace {

std::string lineName(std::size_t index) { return "fracture " + std::to_string(index + 1); }

} // namespace

Expected<FractureLine> AppState::traceLine(const std::vector<glm::vec3>& points) const
{
    return traceFracture(*m_bone.surface, points, m_catalog->path().maxSpan);
}

void AppState::linesChanged(std::optional<std::size_t> line)
{
    auto crosses = [line](const PlateSlot& slot) {
        return slot.placed && slot.planned.across && (!line || std::size_t(*slot.planned.across) == *line);
    };
    for (PlateSlot& slot : m_kept) {
        if (crosses(slot)) {
            edited(slot);
        }
    }
    if (crosses(m_current)) {
        edited(m_current);
    }
    planChanged();
}

Status AppState::addFracturePoint(const glm::vec3& point)
{
    if (!hasBone()) {
        return fail("open a bone surface first");
    }
    std::vector<glm::vec3> points = m_drawnLine ? m_fractures[*m_drawnLine].points : std::vector<glm::vec3>{};
    if (points.size() >= limits::kMaxFracturePoints) {
        return fail("a fracture line has at most " + std::to_string(limits::kMaxFracturePoints) +
                    " points: press Enter to end this one");
    }
    points.push_back(point);
    auto traced = traceLine(points);
    if (!traced) {
        return fail(traced.error());
    }
    if (traced->points.size() < points.size()) { // snapped onto the point before it
        return fail("that point is the line's last point already");
    }
    points.back() = traced->points.back();
    if (!m_drawnLine) {
        m_fractures.push_back({});
        m_drawnLine = m_fractures.size() - 1;
    }
    m_fractures[*m_drawnLine].points = std::move(points);
    linesChanged(m_drawnLine);
    return Done{};
}

bool AppState::removeFracturePoint()
{
    if (!m_drawnLine) {
        return false;
    }
    const std::size_t line = *m_drawnLine;
    std::vector<glm::vec3>& points = m_fractures[line].points;
    points.pop_back();
    if (points.empty()) {
        removeFracture(line);
    } else {
        linesChanged(line);
    }
    return true;
}

Status AppState::endFractureLine()
{
    if (!m_drawnLine) {
        return fail("no fracture line is being drawn");
    }
    if (m_fractures[*m_drawnLine].points.size() < 2) {
        return fail("a fracture line needs two points or more: Alt+click another, or Backspace");
    }
    m_drawnLine.reset();
    ++m_edits; // a step to undo (the line is drawn on again), though the saved plan is the same
    return Done{};
}

AppState::StoppedLine AppState::stopDrawingLine()
{
    if (!m_drawnLine) {
        return StoppedLine::None;
    }
    if (endFractureLine()) {
        return StoppedLine::Ended;
    }
    removeFracturePoint(); // its only point, and with it the line
    return StoppedLine::Removed;
}

Status AppState::rebuildPlannedBone()
{
    auto bone = plannedBone(m_scanned, m_fractures, m_fragments, m_catalog->path().maxSpan);
    if (!bone) {
        return fail(bone.error());
    }
    m_bone = std::move(*bone);
    return Done{};
}

void AppState::settlePlannedBone()
{
    if (rebuildPlannedBone()) {
        return;
    }
    m_fragments.clear();
    if (rebuildPlannedBone()) {
        return;
    }
    for (PlannedFracture& line : m_fractures) {
        line.splitsBone = false;
    }
    m_bone = m_scanned;
}

Status AppState::setSplitsBone(std::size_t index, bool splits)
{
    if (index >= m_fractures.size()) {
        return fail("the plan has no fracture " + std::to_string(index + 1));
    }
    if (m_fractures[index].splitsBone == splits) {
        return Done{};
    }
    if (!m_fragments.empty()) {
        return fail("reset the moved fragments first: splitting the bone numbers its pieces anew");
    }
    const Bone before = m_bone;
    m_fractures[index].splitsBone = splits;
    Status rebuilt = rebuildPlannedBone();
    if (rebuilt && splits && !cutsAnything(before, m_bone)) {
        rebuilt = fail(kSplitCutsNothing);
    }
    if (!rebuilt) {
        m_fractures[index].splitsBone = !splits;
        m_bone = before;
        return rebuilt;
    }
    relayPlates();
    planChanged();
    return Done{};
}

void AppState::removeFracture(std::size_t index)
{
    if (index >= m_fractures.size()) {
        return;
    }
    const bool splitsBone = m_fractures[index].splitsBone;
    m_fractures.erase(m_fractures.begin() + static_cast<std::ptrdiff_t>(index));
    if (splitsBone) {
        settlePlannedBone(); // the pieces it parted are joined again
        relayPlates();
    }
    if (m_drawnLine && *m_drawnLine == index) {
        m_drawnLine.reset();
    } else if (m_drawnLine && *m_drawnLine > index) {
        --*m_drawnLine;
    }
    auto renumber = [index](PlateSlot& slot) {
        std::optional<int>& across = slot.planned.across;
        if (across && std::size_t(*across) == index) {
            across.reset();
        } else if (across && std::size_t(*across) > index) {
            --*across;
        }
    };
    for (PlateSlot& slot : m_kept) {
        renumber(slot);
    }
    renumber(m_current);
    linesChanged(std::nullopt); // every later line has a new number in the fits' reasons
}

std::optional<std::size_t> AppState::fractureNear(const glm::vec3& point) const
{
    return lineWithinReach(tracedLines(), point);
}

Status AppState::placeAcross(std::size_t line, const glm::vec3& near)
{
    const std::vector<FractureLine>& lines = tracedLines();
    if (!hasBone() || line >= lines.size()) {
        return fail(lineName(line) + " is not traced on this bone");
    }
    auto across = plateAcross(m_current.planned, lines[line], static_cast<int>(line), near);
    if (!across) {
        return fail(across.error());
    }
    m_current.planned = std::move(*across);
    m_current.planned.shift = 0.0f;
    m_current.placed = true;
    edited(m_current);
    centreOnGap(); // no gap under it: it stays centred on the line
    return Done{};
}

Status AppState::addParallelPlate(float offset)
{
    const std::optional<int> line = m_current.planned.across;
    const std::vector<FractureLine>& lines = tracedLines();
    if (!m_current.placed || !line) {
        return fail("the current plate crosses no fracture line: Alt+click near a line to place it across");
    }
    if (std::size_t(*line) >= lines.size()) {
        return fail(lineName(std::size_t(*line)) + " is not traced on this bone");
    }
    auto second = parallelPlate(m_current.planned, lines[std::size_t(*line)], *line, offset);
    if (!second) {
        return fail(second.error());
    }
    keep();
    m_current.planned = std::move(*second);
    m_current.planned.shift = 0.0f;
    m_current.placed = true;
    edited(m_current);
    centreOnGap();
    return Done{};
}

} // namespace platefit
