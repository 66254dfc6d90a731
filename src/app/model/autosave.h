// The plan written aside while it is edited, so that a crash loses at most
// half a minute of work: <plan>.autosave.json beside the plan's file (before a
// first save, beside the bone as <bone>_plan.autosave.json, the autosave of the
// plan a first save would write), or, when that folder cannot be written, in
// the user's state folder. Opening a plan whose autosave is newer offers it.
#pragma once

#include <chrono>
#include <filesystem>
#include <optional>

#include "core/expected.h"
#include "planning/plan/plan.h"

namespace platefit {

// Where a plan's autosave goes.
struct AutosavePlaces {
    std::filesystem::path beside;   // <plan folder>/<plan stem>.autosave.json
    std::filesystem::path fallback; // in the state folder, named after beside; empty without one
};

// The autosave places of the plan in file plan (which need not exist yet).
// Plans of the same name in different folders get different fallbacks.
AutosavePlaces autosavePlaces(const std::filesystem::path& plan, const std::filesystem::path& stateFolder);

// The plan a first save of a plan on this bone writes: <bone folder>/<bone stem>_plan.json.
std::filesystem::path defaultPlanPath(const std::filesystem::path& bone);

// $XDG_STATE_HOME/platefit, else $HOME/.local/state/platefit (the XDG base
// directory rules: an unset or empty variable, or a relative path, is ignored);
// empty when neither gives one.
std::filesystem::path stateFolder(const char* xdgStateHome, const char* home);

// The autosave to offer when plan opens: the newer of the places that hold
// one, when it is newer than plan's file (or there is no such file).
std::optional<std::filesystem::path> autosaveToRestore(const AutosavePlaces& places,
                                                       const std::filesystem::path& plan);

class Autosave {
public:
    using Clock = std::chrono::steady_clock;
    static constexpr std::chrono::seconds delay{30};

    explicit Autosave(std::filesystem::path stateFolder) : m_stateFolder(std::move(stateFolder)) {}

    // The plan the autosave belongs to: its file, or defaultPlanPath before a first save.
    void follow(const std::filesystem::path& plan) { m_places = autosavePlaces(plan, m_stateFolder); }
    const AutosavePlaces& places() const { return m_places; }

    // The plan changed: it is written at most delay after the first change not yet written
    // (later changes do not put it off, so a long session of edits is still saved).
    void changed(Clock::time_point now);
    bool due(Clock::time_point now) const { return m_due && now >= *m_due; }
    // Nothing to write: the plan is as it was written, saved or opened.
    void settled() { m_due.reset(); }

    // Writes plan atomically beside its file, or in the fallback when that
    // fails; says where. Either way nothing is due until the next change.
    Expected<std::filesystem::path> write(const Plan& plan);
    // A save, or quit without saving: no autosave is left in either place.
    void remove();

private:
    static Status writeTo(const Plan& plan, const std::filesystem::path& path);

    std::filesystem::path m_stateFolder;
    AutosavePlaces m_places;
    std::optional<Clock::time_point> m_due;
};

} // namespace platefit
