// The times a volume's surfaces took to reach the screen (see surface_timeline.h).
#include "app/model/surface_timeline.h"

#include <cmath>
#include <utility>

namespace platefit {

void SurfaceTimeline::opened()
{
    *this = SurfaceTimeline();
    m_clock.emplace();
}

void SurfaceTimeline::read()
{
    if (m_clock && !m_readMs) {
        m_readMs = m_clock->elapsedMs();
    }
}

void SurfaceTimeline::shown(bool full)
{
    (full ? m_fullPending : m_previewPending) = true;
    std::optional<double>& built = full ? m_fullBuiltMs : m_previewBuiltMs;
    if (m_clock && !built) {
        built = m_clock->elapsedMs();
    }
}

void SurfaceTimeline::drawn()
{
    if (!m_clock) {
        return;
    }
    for (auto [pending, at] :
         {std::pair{&m_previewPending, &m_previewMs}, std::pair{&m_fullPending, &m_fullMs}}) {
        if (*pending && !*at) {
            *at = m_clock->elapsedMs();
        }
        *pending = false;
    }
}

void SurfaceTimeline::ready()
{
    if (m_clock && !m_readyMs) {
        m_readyMs = m_clock->elapsedMs();
    }
}

std::string SurfaceTimeline::summary() const
{
    if (!m_clock) {
        return "";
    }
    std::string text;
    for (auto [name, at] :
         {std::pair{"volume read", &m_readMs}, std::pair{"preview built", &m_previewBuiltMs},
          std::pair{"preview on screen", &m_previewMs}, std::pair{"full mesh built", &m_fullBuiltMs},
          std::pair{"full surface on screen", &m_fullMs}, std::pair{"ready to plan", &m_readyMs}}) {
        if (*at) {
            text += (text.empty() ? "" : ", ") + std::string(name) + " " + std::to_string(std::lround(**at)) +
                    " ms";
        }
    }
    return text;
}

} // namespace platefit
