// The implant builder: ring elements placed at the hole positions along the
// baseline, joined by bridges that follow the baseline samples. The output is one
// closed, outward-oriented 2-manifold shell per plate.
#pragma once

#include <vector>

#include "geometry/expected.h"
#include "geometry/tri_mesh.h"
#include "planning/baseline.h"
#include "planning/catalog.h"

namespace platefit {

struct ImplantRing {
    glm::vec3 center{0.0f};    // where the ring's bone-facing side touches the bone
    glm::vec3 normal{0.0f};    // plate normal there (away from the bone)
    glm::vec3 screwAxis{0.0f}; // unit, into the bone (-normal for a plate on a flat spot)
    float s = 0.0f;            // arc length along the baseline
};

struct Implant {
    TriMesh shell;
    std::vector<ImplantRing> rings;
};

// Fails (with the reason) when the baseline is incomplete or too short for the plate.
Expected<Implant> buildImplant(const PlateSpec& plate, const RingSet& rings, const Baseline& baseline);

} // namespace platefit
