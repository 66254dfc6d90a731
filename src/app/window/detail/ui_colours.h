// The few colours the viewer's panels share with the scene's look.
#pragma once

#include <imgui.h>

#include "planning/fit/plate_fit.h"

namespace platefit {

inline const ImVec4 errorColour(1.0f, 0.42f, 0.36f, 1.0f);
inline const ImVec4 goldColour(0.96f, 0.74f, 0.22f, 1.0f); // the plates' titanium gold

// A verdict's colour in the panel and the kept list: green, amber, red.
inline ImVec4 verdictColour(Verdict verdict)
{
    switch (verdict) {
    case Verdict::Fits: return {0.40f, 0.85f, 0.45f, 1.0f};
    case Verdict::Check: return {1.0f, 0.60f, 0.12f, 1.0f};
    case Verdict::DoesNotFit: return {0.95f, 0.28f, 0.25f, 1.0f};
    }
    return {0.6f, 0.6f, 0.6f, 1.0f};
}

} // namespace platefit
