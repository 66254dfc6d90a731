// A small picture of a catalog plate for the plate model list: its rings at
// their true hole pitches and the bars between them, drawn with ImGui's draw list.
#pragma once

#include <imgui.h>

#include "planning/catalog/catalog.h"

namespace platefit {

// Draws the plate scaled to fit the box (topLeft, size), centred; `longest` is
// the overall length (mm) that fills the box's width, so plates compare in size.
void drawPlateIcon(ImDrawList* list, ImVec2 topLeft, ImVec2 size, const PlateSpec& plate, float longest,
                   ImU32 metal, ImU32 background);

} // namespace platefit
