// Undo and redo of the plan's edits. A step keeps the whole plan as it was
// before its edit (a PlanSnapshot: a few plates and the bone, whose surface is
// shared), so undoing gives back exactly that plan whatever the edit was; a new
// kind of edit (fracture lines) needs only its name here and a call around it.
#pragma once

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <deque>
#include <optional>

#include "app/model/app_state.h"

namespace platefit {

enum class EditKind {
    Place,        // the current plate's centre (a click)
    Turn,         // its aim (the wheel, the Angle field)
    MarkerDrag,   // a baseline marker dragged over the bone
    ResetMarkers, // the dragged markers dropped
    PlateModel,   // another plate from the catalog
    Keep,         // the current plate kept, a new one started
    Edit,         // a kept plate made current again
    Delete,       // a kept plate deleted
    Threshold,    // the bone's surface at another threshold
    CentreOnGap,  // the current plate slid along its path onto the widest gap under it
    FractureLine, // a fracture line drawn, changed or deleted
    Parallel,     // the current plate kept and the second plate of its pair placed along its line
    Mirror,       // the current plate changed for its mirror image (an L plate for the other side)
    Offset,       // the current plate's compression bend (one drag of the field)
    Fragment,     // a fragment of the bone moved: by hand, onto the mirror, or back
};

// How the Undo and Redo buttons name a step: "turn", "marker drag".
const char* editName(EditKind kind);

class EditHistory {
public:
    using Clock = std::chrono::steady_clock;
    static constexpr std::size_t defaultSteps = 200;
    // The bones of other thresholds that steps may hold: each keeps its
    // surface and BVH (tens of MB for a CT), so beyond this the oldest steps go.
    static constexpr std::size_t defaultSurfaces = 8;
    // Turns (wheel notches) and threshold surfaces that follow each other
    // closer than this are one step: a burst of notches is one gesture, and
    // undoing a slip of the wheel should give back the aim before it.
    static constexpr std::chrono::milliseconds burst{1000};

    explicit EditHistory(std::size_t steps = defaultSteps, std::size_t surfaces = defaultSurfaces);

    // An edit starts: the plan as it is now is what undoing it gives back. An
    // edit still open ends first.
    void begin(EditKind kind, const AppState& state, Clock::time_point now);
    // The open edit ends. It is a step when it changed the plan; a turn or a
    // threshold change joins the step before it when that is of the same kind
    // (for a turn: of the same plate) and began less than a burst earlier.
    void end(const AppState& state);
    bool open() const { return m_open.has_value(); }
    // begin, change(state), end: an edit that happens at once.
    template <class Change> void edit(EditKind kind, AppState& state, Clock::time_point now, Change&& change)
    {
        begin(kind, state, now);
        change(state);
        end(state);
    }

    // The plan before the last step; false when there is none. An open edit ends first.
    bool undo(AppState& state);
    // The plan the last undo went back from; false when there is none.
    bool redo(AppState& state);
    // A new plan (opened or restored): no steps either way.
    void clear();

    std::optional<EditKind> nextUndo() const;
    std::optional<EditKind> nextRedo() const;
    std::size_t undoSteps() const { return m_undo.size(); }
    std::size_t redoSteps() const { return m_redo.size(); }

private:
    struct Step {
        EditKind kind = EditKind::Place;
        int plate = 0; // the current plate's id when the step was made (turns join only their plate's)
        PlanSnapshot plan;
        Clock::time_point last{}; // when its last joined edit began
    };
    struct Open {
        Step step;
        std::uint64_t edits = 0; // the state's edit count at begin
    };

    bool joins(const Step& step) const;
    void push(Step step, const AppState& state);
    // Undo or redo: the last step of from is restored, the plan as it was goes to to.
    bool travel(std::deque<Step>& from, std::deque<Step>& to, AppState& state);

    std::size_t m_steps;
    std::size_t m_surfaces;
    std::deque<Step> m_undo; // oldest first
    std::deque<Step> m_redo; // the next redo last
    std::optional<Open> m_open;
    bool m_mayJoin = false; // false after an undo or redo: the next edit is a step of its own
};

} // namespace platefit
