// Where a plate laid on the bone still dips into it: looked at on the real
// bone, under each ring's footprint and across each bar, after the plate's
// chain was laid in its section plane (whose view of the bone across the
// plate's width is only sampled). Each dip is where along the centreline it
// is and how deep, so the chain can be laid again clear of it.
#pragma once

#include <vector>

#include "planning/bone/surface.h"
#include "planning/catalog/catalog.h"
#include "planning/plate/chain_on_bone.h"

namespace platefit {

struct Dip {
    float sigma = 0.0f;      // along the plate's centreline
    float depth = 0.0f;      // of the bone over the plate's underside there, mm
    bool beyondLook = false; // deeper than the look above the underside reaches: depth is that reach
};

// Points of the underside deeper in the bone than `tolerance` (mm).
std::vector<Dip> dipsIntoBone(const Surface& surface, const PlateSpec& plate, const ChainOnBone& chain,
                              float tolerance);

} // namespace platefit
