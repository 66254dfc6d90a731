// What a built plate shows besides its plain shell, worked out from its implant
// and fit with no GL (so the viewer's upload and an offscreen report prepare
// the same thing): a gap for every shell vertex to colour it by, the strips of
// the spans it lies over, and the axes of the screws through its holes.
#pragma once

#include <limits>
#include <vector>

#include <glm/glm.hpp>

#include "planning/fit/plate_fit.h"
#include "planning/plate/implant.h"

namespace platefit {

// A shell vertex with no gap to show: over a span, where there is no bone to
// measure to. Test with std::isnan.
inline constexpr float kGapNotMeasured = std::numeric_limits<float>::quiet_NaN();

// One value per vertex of implant.shell, in mm, for GpuMesh::upload: an
// underside vertex has its gap from the fit's gap map (kGapNotMeasured over a
// span); every other vertex (top, sides, hole walls) takes the value of the
// nearest underside vertex. The underside lies against the bone, out of sight:
// what the surgeon sees is the top, so the top has to carry the gap beneath it.
std::vector<float> shellVertexGaps(const Implant& implant, const Fit& fit);

// A stretch of the plate's path over no bone, drawn as a hatched strip: the
// centreline's points where it leaves the bone and meets it again, the normal
// away from the bone there, and the strip's width across the path, mm.
struct SpanStrip {
    glm::vec3 from{0.0f};
    glm::vec3 to{0.0f};
    glm::vec3 normal{0.0f, 0.0f, 1.0f};
    float width = 0.0f;
};

// The fit's spans (those under the plate) on the plate's centreline, each
// strip `width` mm wide (wider than the bar, so it shows on both sides of it).
std::vector<SpanStrip> spanStrips(const Implant& implant, const Fit& fit, float width);

// A screw through a hole: from the plate's top face at the hole (where its head
// sits) along the screw axis to its tip, the screw's catalog length beyond the
// hole's bottom (the fit's screw_mm is measured from there).
struct ScrewAxis {
    glm::vec3 head{0.0f};
    glm::vec3 tip{0.0f};
};

// The axes of the holes the fit found a screw for, in ring order; a hole with
// no bone under it, or too little for the shortest screw, has none.
std::vector<ScrewAxis> screwAxes(const Implant& implant, const Fit& fit, float plateThickness);

} // namespace platefit
