// When a CT volume's surfaces reached the screen, counted from the moment it
// was opened: read, the preview built and drawn, the full mesh built and drawn, and the bone
// ready to plan on (its BVH built). A --frames run prints it; it is the figure
// bench/volume_first_picture.sh collects.
#pragma once

#include <optional>
#include <string>

#include "core/stopwatch.h"

namespace platefit {

class SurfaceTimeline {
public:
    // A volume is being opened: the clock starts again.
    void opened();
    void read();
    // A surface was built and handed to the view: it counts as on screen at the next drawn().
    void shown(bool full);
    // A frame was drawn and swapped.
    void drawn();
    void ready();

    // "volume read 812 ms, preview on screen 1020 ms, ..."; empty when no volume was opened.
    std::string summary() const;

private:
    std::optional<Stopwatch> m_clock;
    std::optional<double> m_readMs, m_previewBuiltMs, m_previewMs, m_fullBuiltMs, m_fullMs, m_readyMs;
    bool m_previewPending = false, m_fullPending = false;
};

} // namespace platefit
