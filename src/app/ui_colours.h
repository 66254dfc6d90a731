// The few colours the viewer's panels share with the scene's look.
#pragma once

#include <imgui.h>

namespace platefit {

inline const ImVec4 errorColour(1.0f, 0.42f, 0.36f, 1.0f);
inline const ImVec4 goldColour(0.96f, 0.74f, 0.22f, 1.0f); // the plates' titanium gold

} // namespace platefit
