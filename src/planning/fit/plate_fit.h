// How well a built plate fits its bone, measured on the worker with the implant
// (never per frame): the gap map of its underside, every bridge's bend, twist
// and in-plane turn, every hole's bone and screw, and a verdict from the
// catalog's thresholds (plate_verdict.h).
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "planning/bone/surface.h"
#include "planning/catalog/catalog.h"
#include "planning/plate/baseline.h"
#include "planning/plate/implant.h"

namespace platefit {

enum class Verdict { Fits, Check, DoesNotFit };

// "fits", "check", "does not fit".
const char* verdictName(Verdict verdict);

// The gap at one underside vertex: along the underside's normal to the bone;
// negative inside the bone. Over a span (the path crossed a gap there, or no
// bone faces this part of the underside within kGapReach) there is no bone to
// measure to.
struct GapSample {
    std::uint32_t vertex = 0;
    // Off the shape the plate is meant to have: less the compression bend's
    // intended gap there (0 without one); the bone itself is at gapMm + intendedMm.
    float gapMm = 0.0f;
    float intendedMm = 0.0f;
    float areaMm2 = 0.0f; // the share of the underside's area this vertex stands for
    bool overSpan = false;
};

struct RingFit {
    bool onBone = false;          // bone along the screw axis within the catalog's hole_max_gap_mm
    float gapMm = 0.0f;           // from the hole's centre on the underside to the bone along the screw axis
    float boneThicknessMm = 0.0f; // entry to exit along the screw axis, capped at kBoneThicknessCap
    std::optional<float> screwMm; // the longest catalog screw that stays inside the bone by the margin
    bool boneBelow = false;       // bone along the screw axis at all (within kBoneThicknessCap)
    float intendedGapMm = 0.0f;   // the compression bend's gap there: gapMm beyond it is a misfit
    std::uint32_t entryTriangle = 0; // the bone's triangle the screw axis enters (with boneBelow)
};

struct BridgeFit {
    float bendDeg = 0.0f;     // the angle between its two rings' normals
    float inplaneDeg = 0.0f;  // its rings' directions turned about the normal (markers dragged sideways)
    float twistDeg = 0.0f;    // its rings turned about the plate's axis
    bool atLimit = false;     // bent as far as the plate system allows: the bone bends more
    float boneTurnDeg = 0.0f; // how far the bone turns between its rings (+ concave)
};

// Bone is measured along a screw axis to this depth.
inline constexpr float kBoneThicknessCap = 20.0f;
// Gaps are looked for to this distance: bone farther from the underside (seen
// through a gap, behind the bone the plate is on) is not under it.
inline constexpr float kGapReach = 10.0f;

// The holes of a plate that crosses a fracture line, on each side of it
// (fracture.h: left is N x T, looking along the line with the bone's normal up).
struct FractureSides {
    int line = 0;                   // the line's index in the plan; reasons name it "fracture <line + 1>"
    int left = 0;                   // holes on bone left of the line
    int right = 0;                  // and right of it
    std::vector<int> side;          // per hole: +1 left, -1 right, 0 not on bone
    std::vector<float> clearanceMm; // per hole: from its rim to the line, in the bone's tangent
                                    // plane; negative when the line runs through the hole
};

// The holes of a plate on a bone of several fragments, by the fragment each
// screw goes into (fragments.h numbers them, from 1).
struct FragmentScrews {
    std::vector<std::uint32_t> fragment; // per hole: its screw's fragment; 0 not on bone
    std::vector<std::pair<std::uint32_t, int>> screws; // the fragments holding screws, by number, and how many
};

struct Fit {
    std::vector<GapSample> gapMap;
    // Over the underside over bone (spans left out):
    float maxGapMm = 0.0f;
    float meanGapMm = 0.0f;
    float maxPenetrationMm = 0.0f; // of the whole shell, its top and sides included
    float areaWithin05 = 0.0f;     // fraction of the area within 0.5 mm of the bone
    float areaWithin15 = 0.0f;     // and within 1.5 mm
    std::vector<RingFit> rings;
    std::vector<BridgeFit> bridges; // one per bar, as Implant::bridges
    std::vector<Span> spans;        // where no bone is under the plate, across its width (path arc length)
    // A shaped plate's, per arm (Implant::arms), in the arc length of the arm's path; spans stays empty.
    std::vector<std::vector<Span>> armSpans;
    std::optional<FractureSides> fracture; // for a plate across a fracture line
    std::optional<FragmentScrews> fragments; // on a bone of several fragments
    Verdict verdict = Verdict::Fits;
    std::vector<std::string> reasons; // why it is not `fits`, worst first
};

struct FractureLine;

// What the fit is measured from.
struct FitInputs {
    const Surface& surface;
    const PlateSpec& plate;
    const FitThresholds& thresholds;
    const Implant& implant;
    const Baseline& baseline;
    // The fracture line the plate crosses and its index in the plan: its holes
    // are counted on each side. None (or a line of one point): no count.
    const FractureLine* fracture = nullptr;
    int fractureIndex = 0;
    // The bone's fragment by triangle of the surface's mesh (fragmentNumbers):
    // the holes' screws are counted in each fragment. Empty: one piece, no count.
    std::span<const std::uint32_t> fragmentOf = {};
};

Fit measureFit(const FitInputs& inputs);

} // namespace platefit
