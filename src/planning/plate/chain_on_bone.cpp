// From the centreline to the chain and back: the centreline's lateral axis is
// carried along it from the plate's middle by projection (a frame that turns
// with the centreline's bending only), the centreline is developed with it,
// the chain is laid in that plane, and each ring is mapped back by the frame
// of the centreline point nearest it.
#include "planning/plate/chain_on_bone.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <glm/gtc/quaternion.hpp>

#include "mesh/unit_vector.h"
#include "planning/plate/detail/bone_clearance.h"
#include "planning/plate/detail/centreline_plane.h"
#include "planning/plate/detail/chain_walk.h"
#include "planning/plate/detail/plate_chain.h"
#include "planning/plate/plate_invariants.h"

namespace platefit {

namespace {

// The chain's bars bend this much less than the system's minimum radius allows
// (a fraction), and keep their rings' centres this much farther apart than the
// pitch invariant's least (mm): the bar in 3D is the plane one carried onto
// the bone, a little twisted.
constexpr float kBendRadiusMargin = 0.05f;
constexpr float kPitchMargin = 0.1f;
// The chain is laid on a closing a little wider than it can just follow.
constexpr float kFollowMargin = 1.1f;
// A ring whose centre stands this far off the centreline no longer rests on
// the bone there: it keeps the plate's own frame instead of the bone's twist.
constexpr float kRestingLift = 1.0f; // mm
// The chain is laid again at most this often, clear of where it dipped into
// the bone by more than kDipTolerance: over each dip's station, kDipSpread
// either side, what it is laid on is raised by the dip and kDipMargin.
constexpr int kClearingRounds = 3;
constexpr float kDipTolerance = 0.01f; // mm
constexpr float kDipSpread = 0.5f;     // mm
constexpr float kDipMargin = 0.005f;   // mm

ChainLayout chainLayout(const PlateSpec& plate, const std::vector<float>& pitches,
                        std::vector<float> holeOffsets, float middle)
{
    ChainLayout layout;
    layout.bendRadius = plate.system.minBendRadius * (1.0f + kBendRadiusMargin);
    layout.followRadius = plate.system.minBendRadius;
    layout.middleSigma = middle;
    layout.holeOffsets = std::move(holeOffsets);
    layout.ringHalfLength = 0.5f * plate.ringOuterDiameter;
    for (const float pitch : pitches) {
        const float length = pitch - plate.ringOuterDiameter;
        layout.barLengths.push_back(length);
        layout.maxBends.push_back(maxBarBend(length, plate.system.minBendRadius, kBendRadiusMargin,
                                             layout.ringHalfLength, pitch - kPitchShorterBy + kPitchMargin));
        layout.followRadius = std::max(layout.followRadius, kFollowMargin * pitch / layout.maxBends.back());
    }
    return layout;
}

// What a ring laid in the plane would be by its own place on the bone: its
// heading, and its normal turned about it to lie flat on the bone there when it
// rests on it.
struct RingTarget {
    CentrelineFrame frame;
    glm::vec3 direction{1.0f, 0.0f, 0.0f};
    glm::vec3 normal{0.0f, 0.0f, 1.0f};
    float lift = 0.0f;
};

RingTarget targetOf(const CentrelinePlane& plane, const ChainRing& link)
{
    RingTarget target{plane.frameNear(link.centre)};
    const CentrelineFrame& frame = target.frame;
    target.direction = unitOr(frame.mapVector(unit2(link.heading)), frame.tangent);
    const glm::vec3 flat = unitOr(frame.mapVector(leftOf(unit2(link.heading))), frame.normal);
    target.lift = glm::dot(link.centre - frame.foot, frame.up());
    const glm::vec3 bone = perpendicularTo(frame.boneNormal, target.direction);
    const float resting = std::clamp(1.0f - std::abs(target.lift) / kRestingLift, 0.0f, 1.0f);
    target.normal =
        glm::angleAxis(resting * signedAngle(flat, unitOr(bone, flat), target.direction), target.direction) *
        flat;
    return target;
}

// Walks bar `bar` (seen toward +sigma) from ring `from` toward ring `to`, turned
// in its plane toward `to`'s heading on the bone and twisted toward its normal
// there as far as the bar may: the frames, from the port of `from` to that of `to`.
std::vector<PlateFrame> walkToward(const ChainLayout& layout, const ChainBar& bar, std::size_t index,
                                   const RingOnBone& from, const RingTarget& to, int side)
{
    const float s = float(side), R = layout.ringHalfLength;
    const PlateFrame start{from.centre + s * R * from.direction, s * from.direction, from.normal};
    const ChainBar walked = side > 0 ? bar : bar.reversed();
    const glm::vec3 heading = s * to.direction;
    const PlateFrame bent = walkBar(start, walked, s, 0.0f, 0.0f).back();
    // Bent and turned, the bar's whole turn stays within its limit.
    const float most = layout.maxBends[index], bend = std::abs(walked.bend());
    const float room = std::min(inplaneRoom(walked, layout.bendRadius),
                                std::sqrt(std::max(0.0f, most * most - bend * bend)));
    const float inplane = std::clamp(
        signedAngle(perpendicularTo(bent.d, bent.n), perpendicularTo(heading, bent.n), bent.n), -room, room);
    const PlateFrame turned = walkBar(start, walked, s, inplane, 0.0f).back();
    const float twist = std::clamp(
        signedAngle(perpendicularTo(turned.n, turned.d), perpendicularTo(to.normal, turned.d), turned.d),
        -most, most);
    return walkBar(start, walked, s, inplane, twist);
}

// The chain carried onto the bone: its first ring by its own place (or where
// it is held), each next one where its bar, walked from the one before, puts it.
ChainOnBone carry(const Chain& chain, const CentrelinePlane& plane, const ChainLayout& layout,
                  std::size_t first, const RingOnBone* held = nullptr)
{
    const std::size_t n = chain.rings.size();
    const float R = layout.ringHalfLength;
    ChainOnBone placed;
    placed.rings.resize(n);
    placed.bars.resize(n - 1);
    std::vector<RingTarget> targets;
    for (const ChainRing& link : chain.rings) {
        targets.push_back(targetOf(plane, link));
    }
    placed.rings[first] = held ? *held
                               : RingOnBone{targets[first].frame.mapPoint(chain.rings[first].centre),
                                            targets[first].normal, targets[first].direction, 0.0f, 0.0f};
    const auto lay = [&](std::size_t bar, std::size_t from, std::size_t to, int side) {
        std::vector<PlateFrame> walk =
            walkToward(layout, chain.bars[bar], bar, placed.rings[from], targets[to], side);
        const PlateFrame& end = walk.back();
        placed.rings[to] = {end.p + R * end.d, end.n, float(side) * end.d, 0.0f, 0.0f};
        if (side < 0) {
            std::reverse(walk.begin(), walk.end());
        }
        BarOnBone& carried = placed.bars[bar];
        for (std::size_t k = 1; k + 1 < walk.size(); ++k) {
            const float u = float(k) / float(walk.size() - 1);
            carried.frames.push_back({walk[k].p, walk[k].n, float(side) * walk[k].d, u});
        }
    };
    for (std::size_t i = first; i + 1 < n; ++i) {
        lay(i, i, i + 1, 1);
    }
    for (std::size_t i = first; i > 0; --i) {
        lay(i - 1, i, i - 1, -1);
    }
    for (std::size_t i = 0; i < n; ++i) {
        placed.rings[i].sigma = targets[i].frame.sigma;
        placed.rings[i].lift = targets[i].lift;
    }
    for (std::size_t i = 0; i + 1 < n; ++i) {
        BarOnBone& bar = placed.bars[i];
        const float fromSigma = placed.rings[i].sigma + R, toSigma = placed.rings[i + 1].sigma - R;
        for (BarFrame& frame : bar.frames) {
            frame.sigma = glm::mix(fromSigma, toSigma, frame.sigma);
        }
        bar.bendDeg = glm::degrees(chain.bars[i].bend());
        bar.atLimit = chain.atLimit[i] != 0;
        const float from = layout.middleSigma + layout.holeOffsets[i];
        const float to = layout.middleSigma + layout.holeOffsets[i + 1];
        bar.boneTurnDeg = glm::degrees(
            std::remainder(plane.headingAt(to) - plane.headingAt(from), 2.0f * glm::pi<float>()));
    }
    return placed;
}

// What the chain is laid on: the developed centreline raised by the lift the
// plate is meant to stand off the bone with.
DevelopedCurve liftedGround(const CentrelinePlane& plane, const LiftProfile& lift)
{
    DevelopedCurve ground = plane.curve();
    if (!lift.knots.empty()) {
        for (std::size_t j = 0; j < ground.q.size(); ++j) {
            ground.q[j] += lift.at(plane.sigma()[j]) * ground.nu[j];
        }
    }
    return ground;
}

// Lays the chain with `lay` and carries it onto the bone, then lays it again
// over the ground raised wherever the laid plate still dipped into the bone,
// but for dips up to `heldUpTo` along the centreline: they are under a ring
// held where it is (a run's first), which no new lay moves.
template <class Lay>
ChainOnBone clearOfBone(const PlateSpec& plate, const CentrelinePlane& plane, DevelopedCurve ground,
                        const Surface* surface, Lay lay, float heldUpTo = -std::numeric_limits<float>::max())
{
    ChainOnBone placed = lay(ground, std::optional<float>{});
    for (int round = 0; surface && round < kClearingRounds; ++round) {
        std::vector<Dip> dips = dipsIntoBone(*surface, plate, placed, kDipTolerance);
        dips.erase(
            std::remove_if(dips.begin(), dips.end(), [&](const Dip& dip) { return dip.sigma <= heldUpTo; }),
            dips.end());
        if (dips.empty()) {
            break;
        }
        std::vector<float> raise(ground.q.size(), 0.0f);
        for (const Dip& dip : dips) {
            for (std::size_t j = 0; j < raise.size(); ++j) {
                if (std::abs(plane.sigma()[j] - dip.sigma) <= kDipSpread) {
                    raise[j] = std::max(raise[j], dip.depth + kDipMargin);
                }
            }
        }
        for (std::size_t j = 0; j < raise.size(); ++j) {
            ground.q[j] += raise[j] * ground.nu[j];
        }
        placed = lay(ground, placed.tilt);
    }
    return placed;
}

// Where a ring on the bone is in the section plane: its centre by the curve
// point nearest it, its heading by the curve's chord across the ring (a
// single point's tangent may be kinked by the facets under it) turned by the
// ring's own angle to that chord in the section.
ChainRing inPlane(const DevelopedCurve& curve, const std::vector<float>& sigma, float halfLength,
                  const glm::vec3& centre, const glm::vec3& direction)
{
    std::size_t k = 0;
    for (std::size_t j = 1; j < curve.p.size(); ++j) {
        if (glm::distance(curve.p[j], centre) < glm::distance(curve.p[k], centre)) {
            k = j;
        }
    }
    const auto nearestTo = [&](float at) {
        std::size_t best = 0;
        for (std::size_t j = 1; j < sigma.size(); ++j) {
            best = std::abs(sigma[j] - at) < std::abs(sigma[best] - at) ? j : best;
        }
        return best;
    };
    const std::size_t a = nearestTo(sigma[k] - halfLength), b = nearestTo(sigma[k] + halfLength);
    const glm::vec3 off = centre - curve.p[k];
    const glm::vec2 y =
        curve.q[k] + glm::dot(off, curve.t[k]) * curve.tau[k] + glm::dot(off, curve.m[k]) * curve.nu[k];
    if (a == b) {
        const glm::vec2 d =
            glm::dot(direction, curve.t[k]) * curve.tau[k] + glm::dot(direction, curve.m[k]) * curve.nu[k];
        return {y, std::atan2(d.y, d.x)};
    }
    const glm::vec3 chord = curve.p[b] - curve.p[a];
    const glm::vec2 flat = curve.q[b] - curve.q[a];
    const glm::vec3 lateral = glm::normalize(glm::cross(curve.t[k], curve.m[k]));
    const float turn =
        std::atan2(glm::dot(glm::cross(chord, direction), lateral), glm::dot(chord, direction));
    return {y, std::atan2(flat.y, flat.x) + turn};
}

} // namespace

float LiftProfile::at(float sigma) const
{
    if (knots.empty()) {
        return 0.0f;
    }
    if (sigma <= knots.front().x) {
        return knots.front().y;
    }
    for (std::size_t k = 1; k < knots.size(); ++k) {
        if (sigma <= knots[k].x) {
            const float width = knots[k].x - knots[k - 1].x;
            const float w = width > 0.0f ? (sigma - knots[k - 1].x) / width : 1.0f;
            return glm::mix(knots[k - 1].y, knots[k].y, w);
        }
    }
    return knots.back().y;
}

ChainOnBone layOnBone(const PlateSpec& plate, const std::vector<CentrelinePoint>& centreline,
                      float middleSigma, const Surface* surface, const LiftProfile& lift)
{
    const ChainLayout layout = chainLayout(plate, plate.pitches, plate.holeOffsets(), middleSigma);
    const CentrelinePlane plane(centreline, middleSigma, layout.followRadius);
    const std::size_t first = firstLaidRing(layout.holeOffsets.size());
    return clearOfBone(plate, plane, liftedGround(plane, lift), surface,
                       [&](const DevelopedCurve& ground, std::optional<float> tilt) {
                           const Chain laid = layChain(ground, plane.sigma(), layout, tilt);
                           ChainOnBone placed = carry(laid, plane, layout, first);
                           placed.tilt = laid.tilt;
                           return placed;
                       });
}

ChainOnBone layRunOnBone(const PlateSpec& plate, const RunRequest& run,
                         const std::vector<CentrelinePoint>& centreline, float startSigma,
                         const RingOnBone& held, const Surface* surface)
{
    std::vector<float> offsets{0.0f};
    for (const float pitch : run.pitches) {
        offsets.push_back(offsets.back() + pitch);
    }
    ChainLayout layout = chainLayout(plate, run.pitches, std::move(offsets), startSigma);
    layout.aimAbove = run.aimAbove;
    const CentrelinePlane plane(centreline, startSigma, layout.followRadius);
    return clearOfBone(
        plate, plane, liftedGround(plane, run.lift), surface,
        [&](const DevelopedCurve& ground, std::optional<float>) {
            const Chain laid = layChainFrom(
                ground, plane.sigma(), layout,
                inPlane(ground, plane.sigma(), layout.ringHalfLength, held.centre, held.direction));
            RingOnBone start = held;
            start.sigma = startSigma;
            ChainOnBone placed = carry(laid, plane, layout, 0, &start);
            placed.riseNeeded = laid.riseNeeded;
            return placed;
        },
        startSigma + layout.ringHalfLength);
}

} // namespace platefit
