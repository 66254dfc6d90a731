// A shaped plate's elements: one ring per hole and one node per junction
// without a hole, each with a port along every bar of the layout at it, made
// when the catalog is read (a user's layout has no committed OBJ).
#include "planning/catalog/catalog_rings.h"

namespace platefit {

glm::vec3 layoutPortAxis(const glm::vec2& direction) { return {direction.y, 0.0f, direction.x}; }

std::vector<glm::vec3> vertexPortAxes(const PlateLayout& layout, int vertex)
{
    std::vector<glm::vec3> axes;
    for (const std::array<int, 2>& bar : layout.bars) {
        if (bar[0] != vertex && bar[1] != vertex) {
            continue;
        }
        const int other = bar[0] == vertex ? bar[1] : bar[0];
        axes.push_back(layoutPortAxis(glm::normalize(layout.vertex(other) - layout.vertex(vertex))));
    }
    return axes;
}

Expected<std::vector<RingElement>> generateLayoutElements(const PlateSpec& plate)
{
    const RingDimensions dimensions = ringDimensions(plate);
    std::vector<RingElement> elements;
    for (int v = 0; v < plate.layout.vertices(); ++v) {
        const std::vector<glm::vec3> axes = vertexPortAxes(plate.layout, v);
        Expected<RingElement> element =
            plate.layout.isNode(v) ? generateNode(dimensions, axes) : generateRing(dimensions, axes);
        if (!element) {
            const std::string vertex = plate.layout.isNode(v) ? "node " + std::to_string(v - plate.holes())
                                                              : "hole " + std::to_string(v);
            return fail("plate '" + plate.id + "', " + vertex + ": " + element.error());
        }
        elements.push_back(std::move(*element));
    }
    return elements;
}

} // namespace platefit
