// A built plate's holes counted on each side of the fracture line it crosses,
// and in each fragment of the bone.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "planning/fit/plate_fit.h"
#include "planning/plate/fracture.h"

namespace platefit {

// Each hole on bone counted left or right of the line, and every hole's rim
// distance to it (the hole's centre on the plate's underside, its rim
// holeDiameter / 2 from there). A line with no direction has no sides: no
// hole is counted and every one is infinitely far.
FractureSides holesAroundLine(const FractureLine& line, int index, const Implant& implant,
                              const std::vector<RingFit>& holes, float holeDiameter);

// Each hole on bone by the fragment its screw enters (fragmentOf: the
// fragment's number by triangle of the bone), the fragments in number order.
FragmentScrews screwsPerFragment(const std::vector<RingFit>& holes, std::span<const std::uint32_t> fragmentOf);

} // namespace platefit
