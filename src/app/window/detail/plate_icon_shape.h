// A catalog plate's picture for the plate list, as geometry: its layout's bars,
// rings and nodes scaled into a box of pixels, with no drawing, so the tests
// can check that the picture is the plate (plate_icon.h draws it).
#pragma once

#include <vector>

#include "planning/catalog/catalog.h"

namespace platefit {

// Pixels from the box's top-left corner, +y down: the layout's +x is to the
// right and its +y up, so L4-left and L4-right look as the plates lie.
struct PlateIconShape {
    struct Bar {
        glm::vec2 from{0.0f}, to{0.0f};
        float width = 0.0f;
    };
    struct Ring {
        glm::vec2 centre{0.0f};
        float outer = 0.0f, countersink = 0.0f, hole = 0.0f; // radii
    };
    struct Node {
        glm::vec2 centre{0.0f};
        float radius = 0.0f;
    };
    std::vector<Bar> bars;
    std::vector<Ring> rings; // one per hole, in the layout's order
    std::vector<Node> nodes; // one per junction without a hole
};

// What the picture of a plate covers in its own plane, mm: its rings and the
// dots of its nodes.
struct PlateExtent {
    glm::vec2 min{0.0f}, max{0.0f};
    glm::vec2 size() const { return max - min; }
};
PlateExtent plateExtent(const PlateSpec& plate);

// The largest scale (pixels per mm) at which each of the plates fits into a
// box of this size: one scale for the whole list, so the plates compare in size.
float iconScale(const std::vector<const PlateSpec*>& plates, glm::vec2 box);

// The plate at this scale, its extent centred in a box of this size.
PlateIconShape plateIconShape(const PlateSpec& plate, glm::vec2 box, float scale);

} // namespace platefit
