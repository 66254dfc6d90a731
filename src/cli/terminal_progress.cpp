// The CLI's progress line on a terminal (see detail/terminal_progress.h).
#include "cli/detail/terminal_progress.h"

#include <algorithm>
#include <cmath>

#include <unistd.h>

namespace platefit {

void TerminalProgress::report(std::string_view stage, double fraction)
{
    const int percent = static_cast<int>(std::floor(100.0 * std::clamp(fraction, 0.0, 1.0)));
    if (percent == 100) {
        clear();
        return;
    }
    std::lock_guard lock(m_mutex);
    if (stage == m_stage && percent == m_percent) {
        return;
    }
    m_stage.assign(stage);
    m_percent = percent;
    // Carriage return, the line, and "erase to the end of the line" for a shorter one.
    std::fprintf(m_terminal, "\r%s %d%%\x1b[K", m_stage.c_str(), percent);
    std::fflush(m_terminal);
    m_shown = true;
}

void TerminalProgress::clear()
{
    std::lock_guard lock(m_mutex);
    if (m_shown) {
        std::fputs("\r\x1b[K", m_terminal);
        std::fflush(m_terminal);
        m_shown = false;
    }
    m_stage.clear();
    m_percent = -1;
}

bool stderrIsTerminal() { return ::isatty(STDERR_FILENO) == 1; }

} // namespace platefit
