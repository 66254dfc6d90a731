// The fit panel: the FIT section of the Controls panel (the current plate's
// verdict with its reasons, its largest gap and bend, a table of its holes'
// screws, Centre on gap and G, the compression bend's offset), and the legend of the gap colours the 3D view
// paints plates in. Every number comes from the fit the worker measured with
// the implant; nothing here measures anything.
#pragma once

#include "app/window/detail/key_commands.h"
#include "app/window/detail/workbench.h"
#include "render/scene_renderer.h"

namespace platefit {

// A dot in the colour of the plate's verdict (a ring while it is not measured).
void drawVerdictDot(const PlateSlot& slot);

class FitPanel {
public:
    explicit FitPanel(Workbench& bench) : m_bench(bench) {}

    void draw();
    // Over the 3D view's lower-left corner while a plate is coloured by gap.
    void drawGapLegend(const SceneStyle& style);
    bool command(KeyCommand command);

private:
    // Centre on gap: one undo step; the status line says when there is no gap.
    void centreOnGap();
    // The "Offset off bone" field: the current plate's compression bend, one undo step a drag.
    void drawOffset();

    Workbench& m_bench;
};

} // namespace platefit
