// Where no bone is under a plate, as stretches of the bone path's arc length:
// the path's own gaps (spans), the crevices the plate's centreline lies
// across deeper than the plate reaches down (a crack, an open suture), and the
// stations of underside points that find no bone below them, joined where
// they touch. There is no gap to measure there: the bone is not under the plate.
#pragma once

#include <vector>

#include "planning/plate/baseline.h"

namespace platefit {

// The point of the bone path under a plate (the baseline's trace, or its
// samples when it has no trace) at arc length s, linear between its points;
// the path's ends beyond them. The path has a point.
glm::vec3 bonePathPoint(const Baseline& baseline, float s);

// The baseline's spans and the crevices the centreline lies across, that
// reach into [from, to]. A crevice is a run of centreline points lifted off
// the path, more than `depth` above it somewhere: the whole run when its mouth
// (from its first point to its last) is at most `widestMouth` across (a crack,
// an open suture, too narrow for the plate to enter), else the stretches of it
// deeper than `depth` (a broad concavity the plate bridges: the bone beside
// them is under the plate).
std::vector<Span> spansUnder(const Baseline& baseline, const std::vector<CentrelinePoint>& centreline,
                             float from, float to, float depth, float widestMouth);

// `spans` with the `stations` of points with no bone under them added: each run
// of stations no farther apart than `join` is a stretch; touching stretches join.
std::vector<Span> withStations(std::vector<Span> spans, std::vector<float> stations, float join);

} // namespace platefit
