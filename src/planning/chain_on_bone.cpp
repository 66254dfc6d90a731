// From the centreline to the chain and back: the centreline's lateral axis is
// carried along it from the plate's middle by projection (a frame that turns
// with the centreline's bending only), the centreline is developed with it,
// the chain is laid in that plane, and each ring is mapped back by the frame
// of the centreline point nearest it.
#include "planning/chain_on_bone.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <glm/gtc/quaternion.hpp>

#include "geometry/unit_vector.h"
#include "planning/bone_clearance.h"
#include "planning/centreline_plane.h"
#include "planning/plate_chain.h"
#include "planning/plate_invariants.h"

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
// A bar is carried onto the bone in pieces no longer than this.
constexpr float kBarPieceLength = 0.25f; // mm

ChainLayout chainLayout(const PlateSpec& plate, float middle)
{
    ChainLayout layout;
    layout.bendRadius = plate.system.minBendRadius * (1.0f + kBendRadiusMargin);
    layout.followRadius = plate.system.minBendRadius;
    layout.middleSigma = middle;
    layout.holeOffsets = plate.holeOffsets();
    layout.ringHalfLength = 0.5f * plate.ringOuterDiameter;
    for (const float pitch : plate.pitches) {
        const float length = pitch - plate.ringOuterDiameter;
        layout.barLengths.push_back(length);
        layout.maxBends.push_back(maxBarBend(length, plate.system.minBendRadius, kBendRadiusMargin,
                                             layout.ringHalfLength, pitch - kPitchShorterBy + kPitchMargin));
        layout.followRadius = std::max(layout.followRadius, kFollowMargin * pitch / layout.maxBends.back());
    }
    return layout;
}

float signedAngle(const glm::vec3& from, const glm::vec3& to, const glm::vec3& axis)
{
    return std::atan2(glm::dot(glm::cross(from, to), axis), glm::dot(from, to));
}

// The bar carried onto the bone by the frames of its two rings, blended
// smoothly from one to the other so that it leaves and meets each along its
// ring (where the frames agree, as over a section without twist, both carry it
// alike); its normal twists with its rings.
BarOnBone barOnBone(const ChainBar& bar, const CentrelineFrame& from, const CentrelineFrame& to, float fromTwist,
                    float toTwist, float fromSigma, float toSigma)
{
    BarOnBone carried;
    const int pieces = 2 * std::max(2, int(std::ceil(0.5f * bar.length / kBarPieceLength)));
    for (int k = 1; k < pieces; ++k) {
        const float u = float(k) / float(pieces);
        const float w = u * u * (3.0f - 2.0f * u);
        const glm::vec2 x = bar.pointAt(u * bar.length);
        const float heading = bar.headingAt(u * bar.length);
        const auto normalBy = [&](const CentrelineFrame& frame, float twist) {
            const glm::vec3 along = unitOr(frame.mapVector(unit2(heading)), frame.tangent);
            return glm::angleAxis(twist, along) * frame.mapVector(leftOf(unit2(heading)));
        };
        const glm::vec3 p = (1.0f - w) * from.mapPoint(x) + w * to.mapPoint(x);
        const glm::vec3 n = unitOr((1.0f - w) * normalBy(from, fromTwist) + w * normalBy(to, toTwist), from.normal);
        carried.frames.push_back({p, n, glm::vec3(0.0f), glm::mix(fromSigma, toSigma, u)});
    }
    // Tangents from the neighbours (the ports at the ends), normals made perpendicular.
    const glm::vec3 start = from.mapPoint(bar.pivot), end = to.mapPoint(bar.pointAt(bar.length));
    for (std::size_t k = 0; k < carried.frames.size(); ++k) {
        BarFrame& frame = carried.frames[k];
        const glm::vec3 before = k == 0 ? start : carried.frames[k - 1].p;
        const glm::vec3 after = k + 1 == carried.frames.size() ? end : carried.frames[k + 1].p;
        frame.t = unitOr(after - before, from.tangent);
        frame.n = unitOr(frame.n - glm::dot(frame.n, frame.t) * frame.t, frame.n);
    }
    carried.bendDeg = glm::degrees(bar.bend());
    return carried;
}

ChainOnBone carry(const Chain& chain, const CentrelinePlane& plane, const ChainLayout& layout)
{
    const std::size_t n = chain.rings.size();
    ChainOnBone placed;
    placed.rings.resize(n);
    std::vector<CentrelineFrame> frames;
    std::vector<float> twist(n, 0.0f);
    std::vector<glm::vec3> flat(n);
    for (std::size_t i = 0; i < n; ++i) {
        const ChainRing& link = chain.rings[i];
        const CentrelineFrame& frame = frames.emplace_back(plane.frameNear(link.centre));
        RingOnBone& ring = placed.rings[i];
        ring.center = frame.mapPoint(link.centre);
        ring.direction = unitOr(frame.mapVector(unit2(link.heading)), frame.tangent);
        flat[i] = unitOr(frame.mapVector(leftOf(unit2(link.heading))), frame.normal);
        ring.sigma = frame.sigma;
        ring.lift = glm::dot(link.centre - frame.foot, frame.up());
        // Resting on the bone, a ring lies flat on it across the plate too.
        const glm::vec3 bone = frame.boneNormal - glm::dot(frame.boneNormal, ring.direction) * ring.direction;
        const float resting = std::clamp(1.0f - std::abs(ring.lift) / kRestingLift, 0.0f, 1.0f);
        twist[i] = resting * signedAngle(flat[i], unitOr(bone, flat[i]), ring.direction);
    }
    // Laid outward from the chain's first ring, each ring twists from the one
    // before by no more than its bar may bend.
    const std::size_t first = (n - 1) / 2;
    const auto limit = [&](std::size_t i, std::size_t before, std::size_t bar) {
        const float most = layout.maxBends[bar];
        twist[i] = std::clamp(twist[i], twist[before] - most, twist[before] + most);
    };
    for (std::size_t i = first + 1; i < n; ++i) {
        limit(i, i - 1, i - 1);
    }
    for (std::size_t i = first; i > 0; --i) {
        limit(i - 1, i, i - 1);
    }
    for (std::size_t i = 0; i < n; ++i) {
        RingOnBone& ring = placed.rings[i];
        ring.normal = glm::angleAxis(twist[i], ring.direction) * flat[i];
    }
    for (std::size_t i = 0; i + 1 < n; ++i) {
        placed.bars.push_back(barOnBone(chain.bars[i], frames[i], frames[i + 1], twist[i], twist[i + 1],
                                        placed.rings[i].sigma + layout.ringHalfLength,
                                        placed.rings[i + 1].sigma - layout.ringHalfLength));
        placed.bars.back().atLimit = chain.atLimit[i] != 0;
        const float from = layout.middleSigma + layout.holeOffsets[i], to = layout.middleSigma + layout.holeOffsets[i + 1];
        placed.bars.back().boneTurnDeg =
            glm::degrees(std::remainder(plane.headingAt(to) - plane.headingAt(from), 2.0f * glm::pi<float>()));
    }
    return placed;
}

} // namespace

ChainOnBone layOnBone(const PlateSpec& plate, const std::vector<CentrelinePoint>& centreline, float middleSigma,
                      const Surface* surface)
{
    const CentrelinePlane plane(centreline, middleSigma);
    const ChainLayout layout = chainLayout(plate, middleSigma);
    // What the chain is laid on, raised wherever the laid plate still dipped into the bone.
    DevelopedCurve ground = plane.curve();
    ChainOnBone placed = carry(layChain(ground, plane.sigma(), layout), plane, layout);
    for (int round = 0; surface && round < kClearingRounds; ++round) {
        const std::vector<Dip> dips = dipsIntoBone(*surface, plate, placed, kDipTolerance);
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
        placed = carry(layChain(ground, plane.sigma(), layout), plane, layout);
    }
    return placed;
}

} // namespace platefit
