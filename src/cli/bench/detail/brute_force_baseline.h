// The original tool's way to trace a cascade baseline, kept only to measure
// against: every ray tested against every triangle in a region of interest
// around the centre (Möller–Trumbore), no acceleration structure.
#pragma once

#include <cstddef>
#include <vector>

#include "mesh/tri_mesh.h"
#include "planning/plate/baseline.h"

namespace platefit {

struct BruteForceBaseline {
    std::vector<BaselineSample> samples; // one per ray that hit, ordered by s
    std::size_t regionTriangles = 0;     // triangles in the region of interest
};

// The cascade rays: from c + s D + lift N toward -N, lift = halfLength, for s a
// multiple of accuracy in [-halfLength, halfLength]. Each sample is the hit
// nearest the ray's origin among the triangles with a corner within
// 2 halfLength of c; s is its arc length along the hits from the centre ray's.
BruteForceBaseline bruteForceCascade(const TriMesh& mesh, const Placement& placement, float halfLength,
                                     float accuracy);

} // namespace platefit
