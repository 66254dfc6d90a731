// The implant builder: the plate's chain (rigid rings, bars bent within the
// plate system's limits) laid onto its centreline, turned into ring element
// meshes posed with quaternions and bent bars between their ports. The output
// is one closed, outward-oriented 2-manifold shell per plate, and what the fit
// measures it by.
#pragma once

#include <cstdint>
#include <optional>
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
    float intendedGap = 0.0f;  // the compression bend's: how far it is meant to stand off the bone, mm
};

struct ImplantBridge {
    std::vector<BarFrame> frames; // its underside's middle line, port to port (both included)
    bool atLimit = false;         // bent as far as the plate system allows: the bone bends more
    float boneTurnDeg = 0.0f;     // how far the centreline turns between its two rings (+ concave)
    // The layout's vertices it joins (PlateLayout: holes, then nodes): a
    // straight plate's bridges[i] joins i and i + 1.
    int from = 0;
    int to = 0;
};

// A shell vertex on the plate's underside: where the gap to the bone is measured.
struct UndersideVertex {
    std::uint32_t vertex = 0;
    glm::vec3 normal{0.0f};   // the underside's normal there, toward the bone
    float sigma = 0.0f;       // where it is along the centreline (of its arm, on a shaped plate)
    int arm = 0;              // a shaped plate's arm it belongs to
    float intendedGap = 0.0f; // the compression bend's: how far it is meant to stand off the bone, mm
};

// A shaped plate's run of bars laid as one chain: from a ring already laid
// (its first vertex) outward along one direction of the layout, over the
// path traced there on the bone.
struct ImplantArm {
    std::vector<int> vertices; // layout vertices along it, the first the one it starts from
    Baseline baseline;         // its path, arc length from the first vertex's place; its chain is
                               // laid on baseline.centreline
};

struct Implant {
    TriMesh shell;
    std::vector<ImplantRing> rings;     // one per hole, in the layout's order
    std::vector<ImplantRing> nodes;     // a shaped plate's junctions without a hole (layout.nodes)
    std::vector<ImplantBridge> bridges; // a straight plate's bridges[i] joins rings[i] and rings[i + 1]
    std::vector<ImplantArm> arms;       // a shaped plate's; empty for a straight one
    std::vector<UndersideVertex> underside;
    std::vector<CentrelinePoint> centreline; // the one the plate is laid along
    glm::vec3 middle{
        0.0f}; // the middle of the hole pattern on the underside: the plate's reach is measured from it

    // The ring or node at a layout vertex.
    const ImplantRing& vertex(int index) const
    {
        return index < int(rings.size()) ? rings[std::size_t(index)]
                                         : nodes[std::size_t(index) - rings.size()];
    }
};

// Fails (with the reason) when the baseline is incomplete or too short for the
// plate. The plate is laid as a chain (plate_chain.h) onto the baseline's
// centreline with its middle over the baseline's shift. A baseline with no
// centreline is closed here with the plate system's bend radius: over the path
// alone (the baseline is all there is of the bone), or, given the surface,
// over the bone's rise beside it across the plate's width.
Expected<Implant> buildImplant(const PlateSpec& plate, const RingSet& rings, const Baseline& baseline);
// The compression bend of a straight plate: its underside stands offsetMm off
// the bone over the holes either side of where a fracture line crosses its
// path (atS, the path's arc length), or of its middle, falling to 0 at its
// end holes, which stay on the bone.
struct CompressionBend {
    float offsetMm = 0.0f;
    std::optional<float> atS;
};

Expected<Implant> buildImplant(const PlateSpec& plate, const RingSet& rings, const Baseline& baseline,
                               const Surface& surface, const CompressionBend& bend = {});

} // namespace platefit
