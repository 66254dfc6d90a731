// A small picture of a catalog plate for the plate list, drawn with ImGui's
// draw list from its shape (plate_icon_shape.h): bars as lines of their width,
// holes as rings, junctions as dots.
#pragma once

#include <imgui.h>

#include "app/window/detail/plate_icon_shape.h"

namespace platefit {

// The shape with its box's top-left corner at topLeft (screen pixels).
void drawPlateIcon(ImDrawList* list, ImVec2 topLeft, const PlateIconShape& shape, ImU32 metal,
                   ImU32 background);

} // namespace platefit
