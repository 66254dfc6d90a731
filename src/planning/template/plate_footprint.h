// What of a built plate lies on the bone, as a template marks it: the flat
// discs of its rings' undersides and the strips under its bars, projected
// onto the bone, and how far a point is from them. The template's region and
// its seat are measured from it.
#pragma once

#include <vector>

#include <glm/glm.hpp>

#include "planning/catalog/catalog.h"
#include "planning/plate/implant.h"

namespace platefit {

struct FootprintDisc {
    glm::vec3 centre{0.0f}; // the ring's underside centre
    glm::vec3 normal{0.0f, 0.0f, 1.0f};
    float radius = 0.0f;
};

// One straight piece of a bar's underside middle line with the plate's frame there.
struct FootprintStrip {
    glm::vec3 from{0.0f};
    glm::vec3 to{0.0f};
    glm::vec3 normal{0.0f, 0.0f, 1.0f}; // the underside's, away from the bone
    glm::vec3 lateral{0.0f};            // across the bar, in its underside
    float halfWidth = 0.0f;
};

// How far off a disc or strip, along its normal, bone still counts as under
// it: a plate that fits stands at most 1.5 mm off the bone (DESIGN.md), so the
// bone under it is within this; a far sheet of bone (the other side of a thin
// wall) is not.
inline constexpr float kFootprintDepthMm = 2.0f;

struct PlateFootprint {
    std::vector<FootprintDisc> discs;
    std::vector<FootprintStrip> strips;
    glm::vec3 middle{0.0f}; // the plate's middle
    float reach = 0.0f;     // no part of the footprint is farther than this from middle

    // Distance from p to the nearest disc or strip, mm: 0 for a point on one or
    // within kFootprintDepthMm above or below it, else measured across it
    // (in its plane) and beyond that depth.
    float distance(const glm::vec3& p) const;
    // The same to the nearest disc only: the bone under the rings.
    float discsDistance(const glm::vec3& p) const;
};

// The footprint of a built plate: every ring's and node's disc (the catalog's
// ring outer diameter) and every bar's strip (its width).
PlateFootprint plateFootprint(const PlateSpec& plate, const Implant& implant);

} // namespace platefit
