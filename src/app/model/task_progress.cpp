// The viewer's progress of one task (see task_progress.h).
#include "app/model/task_progress.h"

#include <algorithm>

namespace platefit {

void TaskProgress::report(std::string_view stage, double fraction)
{
    std::lock_guard lock(m_mutex);
    if (m_last.stage != stage) {
        m_last.stage.assign(stage);
    }
    m_last.fraction = std::clamp(fraction, 0.0, 1.0);
}

TaskProgress::Reading TaskProgress::read() const
{
    std::lock_guard lock(m_mutex);
    return m_last;
}

} // namespace platefit
