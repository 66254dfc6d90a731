// The status line at the bottom of the window: the bone's name and frame,
// what is being built (a CT's surface with a progress bar and Cancel; a mesh
// being opened, an export, each with its bar), the last message (an error in
// red, and on stderr), and the mouse's hint.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "app/model/app_state.h"
#include "app/model/task_progress.h"
#include "app/window/detail/view_camera.h"

namespace platefit {

class StatusLine {
public:
    void report(const std::string& message, bool error = false);
    // "opened ..." with what the bone's loading noted and a plan's warning (shown as an
    // error); the loading warnings also go to stderr.
    void reportOpened(const Bone& bone, const std::string& message, const std::string& planWarning = "");

    // What is drawn besides the message.
    struct Shown {
        std::string hint;               // what the mouse does now
        std::optional<float> buildsIso; // a bone surface being built at this threshold
        bool buildsPlates = false;
        std::optional<TaskProgress::Reading> surfaceProgress; // how far that surface is: a bar, with Cancel
        // Other work in the background, each a bar: "loading mesh 70%".
        struct Task {
            std::string what; // "loading mesh"
            TaskProgress::Reading progress;
        };
        std::vector<Task> tasks;
    };
    // True when the surface's Cancel was pressed.
    bool draw(const ViewCamera& view, const AppState& state, const Shown& shown) const;

private:
    std::string m_message;
    bool m_isError = false;
};

// The message with what the bone's loading noted (and a plan's warning first).
std::string withLoadingNotes(const Bone& bone, const std::string& message,
                             const std::string& planWarning = "");

} // namespace platefit
