// The plate's centreline: the bone path closed by a rolling circle of the
// plate's smallest bend radius, in the plate's section. It is the curve a bar
// that bends no tighter than that takes when pressed onto the bone: it follows
// convex bone exactly and lies across any groove, gap or concave corner the
// circle cannot enter, and across every span. Holes are placed by arc length
// along it.
#pragma once

#include <vector>

#include "planning/plate/baseline.h"

namespace platefit {

// The closing of the baseline's trace (its samples when it has none) by a
// circle of `radius` rolled on the outside of the bone. The path is first
// developed into its section plane (section_plane.h), closed there, and mapped
// back onto the path. A span counts as bone along its straight line. With a
// surface, the path is first lifted by the bone's rise beside it within
// `halfWidth` (bone_envelope.h): the closing is of what the plate's underside
// rests on across its width.
std::vector<CentrelinePoint> closePath(const Baseline& baseline, float radius,
                                       const Surface* surface = nullptr, float halfWidth = 0.0f);

// The centreline at arc length sigma, interpolated (clamped to its ends).
CentrelinePoint centrelineAt(const std::vector<CentrelinePoint>& centreline, float sigma);

// The centreline's arc length over the bone path's arc length s, and back.
float sigmaOfS(const std::vector<CentrelinePoint>& centreline, float s);
float sOfSigma(const std::vector<CentrelinePoint>& centreline, float sigma);

} // namespace platefit
