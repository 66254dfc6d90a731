// The plate's chain laid on its centreline and carried from the section plane
// back onto the bone: each ring placed by the frame of the centreline nearest
// it, that frame carried along the centreline without the bone's twist, so a
// plate standing off the bone keeps its shape; a ring resting on the bone is
// then turned about its axis to lie flat on it, no more than its bars can
// twist. Each bar is carried by its two rings' frames, blended.
#pragma once

#include <optional>
#include <vector>

#include "planning/bone/surface.h"
#include "planning/catalog/catalog.h"
#include "planning/plate/baseline.h"

namespace platefit {

struct RingOnBone {
    glm::vec3 centre{0.0f};    // the middle of its underside
    glm::vec3 normal{0.0f};    // away from the bone
    glm::vec3 direction{0.0f}; // along the plate toward +sigma
    float sigma = 0.0f;        // where it stands along the centreline
    float lift = 0.0f;         // how far its centre stands off the centreline, mm
};

// A frame of a bar's underside: the middle of its bottom face, the normal
// away from the bone and the tangent toward +sigma.
struct BarFrame {
    glm::vec3 p{0.0f};
    glm::vec3 n{0.0f, 0.0f, 1.0f};
    glm::vec3 t{1.0f, 0.0f, 0.0f};
    float sigma = 0.0f; // where it is along the plate's centreline

    glm::vec3 lateral() const { return glm::cross(t, n); }
};

struct BarOnBone {
    std::vector<BarFrame>
        frames;               // strictly between its ports, an even number of pieces (its middle is a frame)
    float bendDeg = 0.0f;     // how far it bends in the section plane (+ concave)
    bool atLimit = false;     // bent as far as it may be
    float boneTurnDeg = 0.0f; // how far the centreline turns between where its rings belong (+ concave)
};

struct ChainOnBone {
    std::vector<RingOnBone> rings;
    std::vector<BarOnBone> bars; // bars[i] joins rings[i] and rings[i + 1]
    std::optional<float> tilt;   // the first ring's tilt in the section plane, when it was tilted
    float riseNeeded = 0.0f;     // a run's: how far its held first ring would have to rise to clear the bone
};

// How far the plate is meant to stand off the bone along its centreline (the
// compression bend): linear between knots (sigma, lift), constant beyond the
// first and last; none when it has no knots.
struct LiftProfile {
    std::vector<glm::vec2> knots; // ascending sigma
    float at(float sigma) const;
};

// The chain of `plate`, its hole pattern's centre at `middleSigma`, laid on the
// centreline raised by `lift`; given the bone, laid again where it still dips into it.
ChainOnBone layOnBone(const PlateSpec& plate, const std::vector<CentrelinePoint>& centreline,
                      float middleSigma, const Surface* surface, const LiftProfile& lift = {});

// A shaped plate's run of bars in one direction of its layout.
struct RunRequest {
    std::vector<float> pitches;  // centre to centre, from the ring it leaves outward
    std::vector<float> aimAbove; // per ring (the first one's unused): aimed this far above the bone first
    LiftProfile lift;            // the compression bend along it
};

// The run laid outward from the ring `held` (already laid; its direction
// along the run) over the centreline of the run's path, on which `held`
// stands at startSigma. The first ring of the result is `held`; riseNeeded
// says how far it would have to stand higher for the run to clear the bone.
ChainOnBone layRunOnBone(const PlateSpec& plate, const RunRequest& run,
                         const std::vector<CentrelinePoint>& centreline, float startSigma,
                         const RingOnBone& held, const Surface* surface);

} // namespace platefit
