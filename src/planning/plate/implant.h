// The implant builder: the plate's chain (rigid rings, bars bent within the
// plate system's limits) laid onto its centreline, turned into ring element
// meshes posed with quaternions and bent bars between their ports. The output
// is one closed, outward-oriented 2-manifold shell per plate, and what the fit
// measures it by.
#pragma once

#include <cstdint>
#include <vector>

#include "core/expected.h"
#include "mesh/tri_mesh.h"
#include "planning/catalog/catalog.h"
#include "planning/plate/baseline.h"
#include "planning/plate/chain_on_bone.h"

namespace platefit {

struct ImplantRing {
    glm::vec3 centre{0.0f};    // centre of the ring's underside: the bottom of the hole
    glm::vec3 normal{0.0f};    // its normal, away from the bone
    glm::vec3 direction{0.0f}; // along the plate toward +s, perpendicular to normal
    glm::vec3 screwAxis{0.0f}; // unit, into the bone (-normal)
    float s = 0.0f;            // arc length of the bone path under the hole
    float sigma = 0.0f;        // arc length along the plate's centreline
    float lift = 0.0f;         // how far its centre stands off the centreline, mm
};

struct ImplantBridge {
    std::vector<BarFrame> frames; // its underside's middle line, port to port (both included)
    bool atLimit = false;         // bent as far as the plate system allows: the bone bends more
    float boneTurnDeg = 0.0f;     // how far the centreline turns between its two rings (+ concave)
};

// A shell vertex on the plate's underside: where the gap to the bone is measured.
struct UndersideVertex {
    std::uint32_t vertex = 0;
    glm::vec3 normal{0.0f}; // the underside's normal there, toward the bone
    float sigma = 0.0f;     // where it is along the centreline
};

struct Implant {
    TriMesh shell;
    std::vector<ImplantRing> rings;
    std::vector<ImplantBridge> bridges; // bridges[i] joins rings[i] and rings[i + 1]
    std::vector<UndersideVertex> underside;
    std::vector<CentrelinePoint> centreline; // the one the plate is laid along
    glm::vec3 middle{
        0.0f}; // the middle of the hole pattern on the underside: the plate's reach is measured from it
};

// Fails (with the reason) when the baseline is incomplete or too short for the
// plate. The plate is laid as a chain (plate_chain.h) onto the baseline's
// centreline with its middle over the baseline's shift. A baseline with no
// centreline is closed here with the plate system's bend radius: over the path
// alone (the baseline is all there is of the bone), or, given the surface,
// over the bone's rise beside it across the plate's width.
Expected<Implant> buildImplant(const PlateSpec& plate, const RingSet& rings, const Baseline& baseline);
Expected<Implant> buildImplant(const PlateSpec& plate, const RingSet& rings, const Baseline& baseline,
                               const Surface& surface);

} // namespace platefit
