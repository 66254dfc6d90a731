// The plate as the chain it physically is, in the plane it bends in: rigid
// flat rings joined by bars of fixed length, each bent no tighter than the
// plate system allows (so by at most an angle), laid onto the
// plate's centreline developed into that plane. Each ring is pulled flush onto
// the bone at its centre, as its screw pulls it, as far as the bars let it;
// what the bars cannot follow stands off the bone. The chain never folds,
// stretches or reaches out: its shape is its rings and bends.
#pragma once

#include <array>
#include <optional>
#include <vector>

#include "planning/plate/detail/section_plane.h"

namespace platefit {

struct ChainLayout {
    float middleSigma = 0.0f;       // where the centre of the hole pattern lies along the curve
    std::vector<float> holeOffsets; // of each hole from that centre, ascending (PlateSpec::holeOffsets)
    float ringHalfLength = 2.5f;    // from a ring's centre to its port
    std::vector<float> barLengths;  // port to port, one per bar
    std::vector<float> maxBends;    // the most each bar may bend in all, radians
    float bendRadius = 3.0f;        // no arc of a bar is bent tighter, mm
    // The tightest circle the chain can follow with every ring's centre on it
    // (its pitch over its bend limit, at the stiffest bar): where the bone is
    // closed by a wider one, the rings' centres are laid on that closing.
    float followRadius = 20.0f; // mm
    // A run laid from a held ring (layChainFrom): how far above the curve it
    // follows each ring is aimed at first (empty: on it).
    std::vector<float> aimAbove;
};

struct ChainRing {
    glm::vec2 centre{0.0f}; // the middle of its underside
    float heading = 0.0f;   // of its direction toward +sigma
};

// A bar's underside: from a ring's port along `heading`, three arcs, each
// bent evenly: an end arc, the middle, and an end arc as long as the first
// (turns counter-clockwise, radians). So it can follow the bone in its middle
// and bend more where it leaves and meets its rings. Positive turns are
// concave: toward the curve's outside.
struct ChainBar {
    glm::vec2 pivot{0.0f};
    float heading = 0.0f;
    std::array<float, 3> turns{};
    float length = 0.0f;
    float endLength = 0.0f; // of each end arc

    float arcLength(std::size_t k) const { return k == 1 ? length - 2.0f * endLength : endLength; }
    glm::vec2 pointAt(float u) const; // u from 0 to length
    float headingAt(float u) const;
    float bend() const { return turns[0] + turns[1] + turns[2]; }
    float endHeading() const { return heading + bend(); }
    // The same bar laid from its other end.
    ChainBar reversed() const;
};

struct Chain {
    std::vector<ChainRing> rings;
    std::vector<ChainBar> bars; // bars[i] from rings[i]'s port toward +sigma to rings[i + 1]'s
    std::vector<char> atLimit;  // the bar is bent as far as it may be
    float penetration = 0.0f;   // how far the chain goes through the curve (0 when clear of it)
    // How far the first ring was tilted to clear a bone the chain cannot
    // follow (empty: it follows it untilted).
    std::optional<float> tilt;
    // Laid from a held first ring (layChainFrom): how far that ring would have
    // to rise for the chain to clear the bone (0: it clears).
    float riseNeeded = 0.0f;
};

// The most a bar of `length` may bend: no tighter than `minRadius` (with
// `radiusMargin`, a fraction, to spare), and no more than keeps the centres of
// its rings (each `ringHalfLength` from its port) at least `shortestPitch`
// apart, however its bend is spread along it (and however it turns in its
// plane as well: a bar's turns all count toward it).
float maxBarBend(float length, float minRadius, float radiusMargin, float ringHalfLength,
                 float shortestPitch);

// The ring the chain is laid from, the others from it outward: the middle one,
// or the one before the middle of an even plate (of `rings`, at least one).
inline std::size_t firstLaidRing(std::size_t rings) { return (rings - 1) / 2; }

// Lays the chain onto `curve` (a developed centreline: q its points, nu its
// outward normals, to the left of +sigma), whose arc lengths are `sigma`.
// Where it cannot follow the curve, the first ring's tilts are searched for
// the one whose lowest clear lift leaves the rings nearest the bone; given
// `tilt` (that of a chain laid before on much the same curve), that tilt is
// tried alone first, and searched around only when no lift clears there.
Chain layChain(const DevelopedCurve& curve, const std::vector<float>& sigma, const ChainLayout& layout,
               std::optional<float> tilt = std::nullopt);

// A shaped plate's run of bars: the chain laid from its first ring `held`
// (the ring it leaves, laid before) outward toward +sigma only, that ring kept
// where it is. `layout.holeOffsets` start at 0 (the held ring); where the
// chain cannot clear the bone from it, riseNeeded says how far it would have
// to stand higher.
Chain layChainFrom(const DevelopedCurve& curve, const std::vector<float>& sigma, const ChainLayout& layout,
                   const ChainRing& held);

} // namespace platefit
