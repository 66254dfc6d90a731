// Picks of the bone's outer surface. A ray that first meets the outer surface
// lands there, as Surface::pick has it. One that meets the inside of the bone
// (a back face seen through a gap or a hole), or threads through a gap and meets
// bone far behind it, does not: the point is taken in the gap, on the ray, at
// the level of the outer surface around it. The viewer's clicks (the plate's
// centre, a fracture line's point, a marker drag) and the points typed on the
// command line (--center, --across, --fracture) land by these rules alike.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "core/expected.h"
#include "mesh/ray.h"
#include "planning/bone/surface.h"

namespace platefit {

// How far around a ray the outer surface of a gap is looked for, mm: half the
// shipped catalog's max_span_mm (a plate spans no wider gap, so a wider one is
// no gap to land in).
inline constexpr float kDefaultGapReachMm = 5.0f;

// What a ray meets must lie at least this much deeper than the outer surface
// around it to be seen through a gap, mm: the floor of a shallower groove or
// crease is bone the surgeon clicked on.
inline constexpr float kMinGapDepthMm = 3.0f;

struct OuterHit {
    glm::vec3 point{0.0f};
    glm::vec3 normal{0.0f, 0.0f, 1.0f}; // unit, outward: the bone's there, the outer surface's around a gap
    bool inGap = false;                 // off the bone, in a gap at the level of the outer surface around it
    std::optional<std::uint32_t> triangle; // the bone's triangle when on bone
    float distance = 0.0f;                 // along the ray, in units of |direction| (as SurfaceHit's)
};

// Where the ray lands on the outer surface. Its first hit, exactly as
// Surface::pick finds it, when that is a front face and no gap is around it.
// How far a point typed in by hand may be off the bone: a little (5 mm, or 5%
// of the surface's diagonal), not a part of the skull.
float snapReach(const Surface& surface);

// The surface point nearest a point typed in by hand, within snapReach. `what`
// names the point in the message: "no surface within 5.0 mm of the centre
// (1.0, 2.0, 3.0)".
Expected<SurfaceHit> snapToSurface(const Surface& surface, const glm::vec3& point, const std::string& what);

// In a gap (outer surface on opposite sides of the ray within gapReach mm, at
// least kMinGapDepthMm nearer than what the ray meets, with a step between), at
// the depth of that outer surface, with its mean normal. Fails with a message
// when the ray meets no bone, or only the inside of the bone with no outer
// surface around.
Expected<OuterHit> pickOuterSurface(const Surface& surface, const Ray& ray,
                                    float gapReach = kDefaultGapReachMm);

// A point typed in by hand, snapped as snapToSurface does (the nearest bone
// within its reach; `what` names the point in the message). A point that lies
// in a gap instead lands in the gap at the level of the outer surface around
// it, never on bone behind it: the outer pick along the outward normal of the
// surface around the point (area-weighted facet normals, so a gap's walls
// cancel), from above it.
Expected<OuterHit> snapToOuterSurface(const Surface& surface, const glm::vec3& point, const std::string& what,
                                      float gapReach = kDefaultGapReachMm);

} // namespace platefit
