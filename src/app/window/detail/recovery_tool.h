// Recovery: not losing work. The autosave is written while the plan is
// edited (and at once when a plate is kept), follows the plan's file, and is
// removed when the plan is saved or given up; a plan opened with an autosave
// newer than itself offers it back (the restore prompt).
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>

#include "app/model/autosave.h"
#include "app/window/detail/workbench.h"

namespace platefit {

class RecoveryTool {
public:
    RecoveryTool(Workbench& bench, std::filesystem::path stateFolder)
        : m_bench(bench), m_autosave(std::move(stateFolder))
    {
    }

    // A plan was opened (or restored) whose file is, or will be, plan: the
    // autosave follows it, and one newer than it is offered. discardOld: the
    // plan it replaced was given up, and its autosave goes.
    void planOpened(const std::filesystem::path& plan, bool discardOld);
    // The plan was saved to plan: no autosave is left of it, nor of the one before.
    void planSaved(const std::filesystem::path& plan);
    // The plan is given up (quit without saving).
    void discard() { m_autosave.remove(); }
    // The window closes with nothing to lose: an autosave this session wrote holds nothing of value.
    void closing();

    // Once a frame: the autosave timer sees the plan's changes and writes when due.
    void tick();
    void writeAutosave();

    // While an autosave is offered, the keys wait and the autosave is never written over.
    bool offering() const { return m_restoreOffer.has_value(); }
    // The restore prompt; the autosave to restore once Restore is pressed.
    std::optional<std::filesystem::path> drawRestorePrompt();
    // The autosave offered was restored (the plan counts as unsaved).
    void restored();

private:
    void settled(); // the plan is as on disk: nothing to autosave

    Workbench& m_bench;
    Autosave m_autosave;
    std::uint64_t m_seen = 0;                            // the state's edit count the autosave timer has seen
    bool m_wrote = false;                                // this session wrote the autosave now in its place
    std::optional<std::filesystem::path> m_restoreOffer; // an autosave newer than the plan just opened
};

} // namespace platefit
