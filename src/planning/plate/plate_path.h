// A plate's path on the bone: the baseline traced both ways from the centre
// and, when asked, covered by the plate's closed centreline.
#pragma once

#include "planning/plate/baseline.h"

namespace platefit {

// Traces the baseline of the request: both sides, resampled and joined, with
// its centreline closed when the request gives a closing radius.
Baseline computeBaseline(const Surface& surface, const BaselineRequest& request);

} // namespace platefit
