// Plates and fracture lines: the plan's lines traced on the bone, a plate
// placed across a line, and the second plate of a pair beside it.
#pragma once

#include <optional>
#include <vector>

#include "planning/plan/plan.h"
#include "planning/plate/fracture.h"

namespace platefit {

// The plan's lines traced on the bone, in plan order; fails when a point of one
// has no bone near it ("fracture 2: no surface within ...").
Expected<std::vector<FractureLine>>
traceFractures(const Surface& surface, const std::vector<PlannedFracture>& fractures, float maxSpan);

// The plate moved onto line `index` (of the plan's lines) at the line's point
// nearest `near` (its middle when none is given), aimed across the line there
// (of the two ways across, the one nearer the plate's old direction). Its
// markers are dropped: they belonged to the old place. Build it with
// PlateRequest::centreOnGap so that a gap under it lies at its middle. Fails
// for a line with no direction (one point).
Expected<PlannedPlate> plateAcross(PlannedPlate plate, const FractureLine& line, int index,
                                   const std::optional<glm::vec3>& near);

// The second plate of a pair: the same model, kept false, `offset` mm along
// the line from where `first` crosses it (positive toward the line's last
// point, negative toward its first), across the line there and turned the way
// `first` is. Fails when that is past an end of the line.
Expected<PlannedPlate> parallelPlate(const PlannedPlate& first, const FractureLine& line, int index,
                                     float offset = kParallelOffsetMm);

} // namespace platefit
