// Shared checks of the baseline tests: building a surface, tracing a baseline
// and the properties every baseline must have whatever the shape.
#pragma once

#include "planning/plate/baseline.h"

namespace platefit::test {

constexpr float kHalfLength = 18.5f; // M-4322: 35 mm / 2 + 1 mm

std::shared_ptr<const Surface> surfaceOf(TriMesh mesh);

// Angle between two vectors, accurate for small angles too.
float degreesBetween(const glm::vec3& a, const glm::vec3& b);

Baseline trace(const Surface& surface, glm::vec3 centre, glm::vec3 normal, glm::vec3 direction,
               BaselineMethod method = BaselineMethod::Walk, float halfLength = kHalfLength);

// Ordered by s with one s = 0; each sample on the mesh (< 0.01 mm; a sample over
// a span anywhere) with a unit normal; no two consecutive samples more than
// spacing + tolerance apart; and when complete, all spacing (+- tolerance)
// apart, covering +-halfLength.
void checkWellFormed(const Surface& surface, const Baseline& baseline, float spacing = 1.0f,
                     float tolerance = 0.05f, float halfLength = kHalfLength);

} // namespace platefit::test
