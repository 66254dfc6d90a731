// Running another program (the PDF printer) as a child: its argv as given,
// never through a shell, so no word of it is read as shell syntax; stdin from
// /dev/null, stdout and stderr into a log file; in a process group of its own,
// killed whole when it runs past its time.
#pragma once

#include <chrono>
#include <filesystem>
#include <string>
#include <vector>

#include "core/expected.h"

namespace platefit {

struct ChildCommand {
    std::filesystem::path program;      // an absolute path: no search
    std::vector<std::string> arguments; // after argv[0], the program's own path
    std::filesystem::path log;          // its stdout and stderr
    std::chrono::milliseconds limit{60000};
};

// Done when it exits with status 0. Fails with what happened otherwise: it
// could not be started, "exited with status 1", "was killed by signal 11", or
// "did not finish within 60 s" (then it is killed).
Status runChild(const ChildCommand& command);

} // namespace platefit
