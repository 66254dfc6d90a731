// Rigid registration of points onto a surface: point-to-plane ICP with
// trimming. Each round pairs every point, as moved so far, with its closest
// point on the surface (Embree's closest-point query), leaves out the pairs
// whose normals disagree and the worst share of the rest, and solves the small
// linear system of the motion that best closes the remaining pairs' distances
// along the surface's normals (Eigen).
#pragma once

#include <cstddef>
#include <span>

#include <glm/glm.hpp>

#include "planning/bone/surface.h"
#include "planning/fragments/rigid_motion.h"

namespace platefit::detail {

struct IcpOptions {
    int maxIterations = 60;
    double trimmed = 0.2;      // the share of the pairs left out, the farthest
    double convergedMm = 1e-4; // a round moving no point more than this ends it
    float pairReachMm = 20.0f; // a point with no surface within this has no pair
};

struct IcpResult {
    RigidMotion motion; // moves the points onto the surface
    double rmsMm = 0.0; // distance of the kept pairs, after the last round
    int iterations = 0;
    std::size_t pairs = 0; // kept in the last round
};

// points and their unit normals (as long as points), moved by start before the first round.
IcpResult registerToSurface(std::span<const glm::dvec3> points, std::span<const glm::dvec3> normals,
                            const Surface& surface, const RigidMotion& start, const IcpOptions& options = {});

} // namespace platefit::detail
