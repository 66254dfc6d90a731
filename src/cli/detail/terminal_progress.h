// The CLI's progress line: on a terminal, long work (reading a volume, its
// isosurface, loading a large mesh, an export of many plates, the report's
// pictures) shows one line on stderr, rewritten in place ("isosurface 62%"),
// and cleared when the work is done, so nothing of it stays in the output.
// In a pipe, or with --quiet, there is no line (the command gets no Progress).
#pragma once

#include <cstdio>
#include <mutex>
#include <string>

#include "core/progress.h"

namespace platefit {

class TerminalProgress final : public Progress {
public:
    explicit TerminalProgress(std::FILE* terminal) : m_terminal(terminal) {}
    ~TerminalProgress() override { clear(); }
    TerminalProgress(const TerminalProgress&) = delete;
    TerminalProgress& operator=(const TerminalProgress&) = delete;

    // Rewrites the line when the stage or the whole percent changes; a stage
    // at 100% is done, and its line erased (so a message after it starts clean).
    void report(std::string_view stage, double fraction) override;
    // Erases the line (before a message is printed, and at the end).
    void clear();

private:
    std::FILE* m_terminal;
    std::mutex m_mutex;
    std::string m_stage;
    int m_percent = -1;
    bool m_shown = false;
};

// True when stderr is a terminal (the progress line's condition, with no --quiet).
bool stderrIsTerminal();

} // namespace platefit
