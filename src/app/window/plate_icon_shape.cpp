// The icon is made of the catalog's dimensions and layout, so a new plate in
// plates.json gets a true picture without new code.
#include "app/window/detail/plate_icon_shape.h"

#include <algorithm>
#include <limits>

namespace platefit {
namespace {

// A junction is drawn wider than its bars, or it would not show where the arms meet.
float nodeRadius(const PlateSpec& plate) { return 0.75f * plate.barWidth; }

} // namespace

PlateExtent plateExtent(const PlateSpec& plate)
{
    const PlateLayout& layout = plate.layout;
    if (layout.vertices() == 0) {
        return {};
    }
    PlateExtent extent{glm::vec2(std::numeric_limits<float>::max()),
                       glm::vec2(std::numeric_limits<float>::lowest())};
    for (int v = 0; v < layout.vertices(); ++v) {
        const float reach = layout.isNode(v) ? nodeRadius(plate) : 0.5f * plate.ringOuterDiameter;
        extent.min = glm::min(extent.min, layout.vertex(v) - glm::vec2(reach));
        extent.max = glm::max(extent.max, layout.vertex(v) + glm::vec2(reach));
    }
    return extent;
}

float iconScale(const std::vector<const PlateSpec*>& plates, glm::vec2 box)
{
    float scale = std::numeric_limits<float>::max();
    for (const PlateSpec* plate : plates) {
        const glm::vec2 size = plateExtent(*plate).size();
        if (size.x > 0.0f && size.y > 0.0f) {
            scale = std::min({scale, box.x / size.x, box.y / size.y});
        }
    }
    return scale == std::numeric_limits<float>::max() ? 1.0f : scale;
}

PlateIconShape plateIconShape(const PlateSpec& plate, glm::vec2 box, float scale)
{
    const PlateLayout& layout = plate.layout;
    const PlateExtent extent = plateExtent(plate);
    const glm::vec2 middle = 0.5f * (extent.min + extent.max);
    // The layout's +y is up on the screen, whose pixels count downward.
    auto pixel = [&](glm::vec2 mm) {
        return 0.5f * box + scale * glm::vec2(mm.x - middle.x, middle.y - mm.y);
    };
    PlateIconShape shape;
    for (const auto& [a, b] : layout.bars) {
        if (a >= 0 && b >= 0 && a < layout.vertices() && b < layout.vertices()) {
            shape.bars.push_back({pixel(layout.vertex(a)), pixel(layout.vertex(b)), plate.barWidth * scale});
        }
    }
    for (const glm::vec2& hole : layout.holes) {
        shape.rings.push_back({pixel(hole), 0.5f * plate.ringOuterDiameter * scale,
                               0.5f * plate.countersinkDiameter * scale, 0.5f * plate.holeDiameter * scale});
    }
    for (const glm::vec2& node : layout.nodes) {
        shape.nodes.push_back({pixel(node), nodeRadius(plate) * scale});
    }
    return shape;
}

} // namespace platefit
