// Where no bone is under a plate, as stretches of the bone path's arc length:
// the path's own gaps (spans), the crevices the plate's centreline lies
// across deeper than the plate reaches down (a crack, an open suture), and the
// stations of underside points that find no bone below them, joined where
// they touch. There is no gap to measure there: the bone is not under the plate.
#pragma once

#include <vector>

#include "planning/baseline.h"

namespace platefit {

// The baseline's spans, and the stretches where its centreline lies more than
// `depth` above the bone path under it, that reach into [from, to].
std::vector<Span> spansUnder(const Baseline& baseline, const std::vector<CentrelinePoint>& centreline, float from,
                             float to, float depth);

// `spans` with the `stations` of points with no bone under them added: each run
// of stations no farther apart than `join` is a stretch; touching stretches join.
std::vector<Span> withStations(std::vector<Span> spans, std::vector<float> stations, float join);

} // namespace platefit
