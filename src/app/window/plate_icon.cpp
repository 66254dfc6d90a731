// The icon uses the catalog's dimensions, so a new plate in plates.json gets a
// true picture without new code.
#include "app/window/detail/plate_icon.h"

#include <algorithm>

namespace platefit {

void drawPlateIcon(ImDrawList* list, ImVec2 topLeft, ImVec2 size, const PlateSpec& plate, float longest,
                   ImU32 metal, ImU32 background)
{
    float scale = (size.x - 4.0f) / std::max(longest, plate.overallLength());
    scale = std::min(scale, (size.y - 2.0f) / plate.ringOuterDiameter);
    ImVec2 mid(topLeft.x + size.x * 0.5f, topLeft.y + size.y * 0.5f);
    std::vector<float> holes = plate.holeOffsets();
    float bar = std::max(2.0f, plate.barWidth * scale);
    if (holes.size() > 1) {
        list->AddRectFilled(ImVec2(mid.x + holes.front() * scale, mid.y - bar * 0.5f),
                            ImVec2(mid.x + holes.back() * scale, mid.y + bar * 0.5f), metal);
    }
    float ring = plate.ringOuterDiameter * 0.5f * scale;
    float sink = plate.countersinkDiameter * 0.5f * scale;
    float hole = plate.holeDiameter * 0.5f * scale;
    for (float offset : holes) {
        ImVec2 c(mid.x + offset * scale, mid.y);
        list->AddCircleFilled(c, ring, metal, 24);
        list->AddCircle(c, sink, background, 24, 1.0f);
        list->AddCircleFilled(c, hole, background, 20);
    }
}

} // namespace platefit
