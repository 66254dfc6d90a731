// The plate's icon on the panel (see plate_icon.h).
#include "app/window/detail/plate_icon.h"

#include <algorithm>

namespace platefit {

void drawPlateIcon(ImDrawList* list, ImVec2 topLeft, const PlateIconShape& shape, ImU32 metal,
                   ImU32 background)
{
    auto at = [&](glm::vec2 p) { return ImVec2(topLeft.x + p.x, topLeft.y + p.y); };
    // Under a pixel wide a bar would vanish from a small icon: it stays a hairline.
    for (const PlateIconShape::Bar& bar : shape.bars) {
        list->AddLine(at(bar.from), at(bar.to), metal, std::max(1.0f, bar.width));
    }
    for (const PlateIconShape::Node& node : shape.nodes) {
        list->AddCircleFilled(at(node.centre), node.radius, metal, 16);
    }
    for (const PlateIconShape::Ring& ring : shape.rings) {
        list->AddCircleFilled(at(ring.centre), ring.outer, metal, 24);
        list->AddCircle(at(ring.centre), ring.countersink, background, 24, 1.0f);
        list->AddCircleFilled(at(ring.centre), ring.hole, background, 20);
    }
}

} // namespace platefit
