// Undo and redo: steps of whole plans, joined in bursts, bounded in number and
// in the surfaces they hold (see edit_history.h).
#include "app/model/edit_history.h"

#include <algorithm>
#include <set>
#include <utility>

namespace platefit {

const char* editName(EditKind kind)
{
    switch (kind) {
    case EditKind::Place: return "place";
    case EditKind::Turn: return "turn";
    case EditKind::MarkerDrag: return "marker drag";
    case EditKind::ResetMarkers: return "reset markers";
    case EditKind::PlateModel: return "plate model";
    case EditKind::Keep: return "keep";
    case EditKind::Edit: return "edit";
    case EditKind::Delete: return "delete";
    case EditKind::Threshold: return "threshold";
    case EditKind::CentreOnGap: return "centre on gap";
    case EditKind::FractureLine: return "fracture line";
    case EditKind::Parallel: return "parallel plate";
    case EditKind::Mirror: return "mirror";
    case EditKind::Offset: return "offset";
    case EditKind::Fragment: return "fragment move";
    }
    return "edit";
}

EditHistory::EditHistory(std::size_t steps, std::size_t surfaces)
    : m_steps(std::max<std::size_t>(steps, 1)), m_surfaces(surfaces)
{
}

void EditHistory::begin(EditKind kind, const AppState& state, Clock::time_point now)
{
    end(state);
    m_open = Open{Step{kind, state.current().id, state.snapshot(), now}, state.editCount()};
}

bool EditHistory::joins(const Step& step) const
{
    if (!m_mayJoin || m_undo.empty()) {
        return false;
    }
    const Step& last = m_undo.back();
    const bool joinable = step.kind == EditKind::Turn || step.kind == EditKind::Threshold;
    return joinable && last.kind == step.kind && (step.kind != EditKind::Turn || last.plate == step.plate) &&
           step.last - last.last < burst;
}

void EditHistory::end(const AppState& state)
{
    if (!m_open) {
        return;
    }
    Open open = std::move(*m_open);
    m_open.reset();
    if (state.editCount() == open.edits) {
        return; // nothing changed: a click on a marker that did not move, a model already chosen
    }
    if (joins(open.step)) {
        m_undo.back().last = open.step.last; // the burst goes on; its step keeps the plan before it
        return;
    }
    push(std::move(open.step), state);
}

void EditHistory::push(Step step, const AppState& state)
{
    m_redo.clear();
    m_undo.push_back(std::move(step));
    m_mayJoin = true;
    while (m_undo.size() > m_steps) {
        m_undo.pop_front();
    }
    // The surfaces the steps hold besides the one shown, the oldest steps
    // dropped until few enough are left.
    auto heldSurfaces = [&] {
        std::set<const Surface*> held;
        for (const Step& s : m_undo) {
            if (s.plan.bone.surface && s.plan.bone.surface != state.bone().surface) {
                held.insert(s.plan.bone.surface.get());
            }
        }
        return held.size();
    };
    while (!m_undo.empty() && heldSurfaces() > m_surfaces) {
        m_undo.pop_front();
    }
}

bool EditHistory::travel(std::deque<Step>& from, std::deque<Step>& to, AppState& state)
{
    end(state);
    if (from.empty()) {
        return false;
    }
    Step step = std::move(from.back());
    from.pop_back();
    // The plan as it is now is where going the other way leads back to.
    to.push_back({step.kind, state.current().id, state.snapshot(), step.last});
    state.restore(std::move(step.plan));
    m_mayJoin = false;
    return true;
}

bool EditHistory::undo(AppState& state) { return travel(m_undo, m_redo, state); }

bool EditHistory::redo(AppState& state) { return travel(m_redo, m_undo, state); }

void EditHistory::clear()
{
    m_undo.clear();
    m_redo.clear();
    m_open.reset();
    m_mayJoin = false;
}

std::optional<EditKind> EditHistory::nextUndo() const
{
    return m_undo.empty() ? std::nullopt : std::optional(m_undo.back().kind);
}

std::optional<EditKind> EditHistory::nextRedo() const
{
    return m_redo.empty() ? std::nullopt : std::optional(m_redo.back().kind);
}

} // namespace platefit
