// Laying the chain: the ring nearest the plate's middle is put flush on the
// curve the chain can follow first, then each bar in turn outward is bent so
// that the next ring's centre lands on that curve, flush with it, or as near
// as the bar's bend limits let it, and never through the bone's curve. When a
// bar cannot bend far enough to keep clear (a concave corner sharper than the
// plate can follow), the first ring is lifted and tilted, as little as clears
// it: the plate then bridges the corner, standing off the bone.
#include "planning/plate/detail/plate_chain.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <optional>

#include "planning/plate/detail/plane_curve.h"

namespace platefit {

namespace {

constexpr float kPi = 3.14159265f;
// The chain's underside is looked at this often (the curve's own spacing);
// a ring is flat, its underside less often.
constexpr float kShapeSpacing = 0.25f; // mm
constexpr float kRingSpacing = 0.5f;   // mm
// Through the curve by this little is touching it: a bar leaving a flat ring
// that rests on its ends in a concave bend dips this far (the fit allows 0.05).
constexpr float kTouching = 0.02f; // mm
// A bar raised to clear the curve is raised until this clear, so that it is
// clear by kTouching whatever the float rounding of the bends.
constexpr float kRaisedClear = 0.5f * kTouching;
// The curve is looked for this far around a point of the chain; farther points
// keep the side of the one before.
constexpr float kNearCurve = 1.0f; // mm
// Where a ring's centre stands is looked for this far from the curve while its
// bar is bent, and this far when the chain is judged.
constexpr float kNearReach = 2.0f; // mm
constexpr float kFarReach = 12.0f; // mm
// How precisely a bend is found, how many looks a bar's bend range gets, and
// how often a ring is turned flush with the curve.
constexpr int kBendHalvings = 14;
// A ring's centre is put on the curve to within kRootHeight (mm), in at most
// kRootSteps looks, or a bend found to within kRootWidth (radians).
constexpr int kRootSteps = 24;
constexpr float kRootHeight = 1e-5f;
constexpr float kRootWidth = 1e-7f;
constexpr int kBendScan = 8;
constexpr int kFlushRounds = 2;
// A chain laid from its first ring steps back this often, on each side, to
// aim a ring higher (and lifts the first ring this often).
constexpr int kBackSteps = 3;
// A bar's end arcs are a quarter of it, or this long on a long bar: they take
// the turn a bar makes to leave and meet its flush rings.
constexpr float kEndArc = 0.5f; // mm
// The chain may reach past the traced curve (it is shorter than its path over a
// concave bend): the curve is taken to go on straight this far, its points
// this far apart (a closing's arc resting on the straight run-on between two
// of them dips under it by at most an eighth of the spacing squared over its
// radius: 0.002 mm on the 20 mm closing the rings follow).
constexpr float kRunOn = 12.0f;       // mm
constexpr float kRunOnSpacing = 0.5f; // mm
// The first ring is lifted and tilted no more than this to clear the bone.
constexpr float kLeastLift = 0.05f;      // mm
constexpr float kMostLift = 12.8f;       // mm
constexpr float kMostTilt = 0.25f * kPi; // radians
constexpr int kTiltScan = 7;
constexpr int kTiltHalvings = 3;
constexpr int kLiftHalvings = 5;

// A point `u` along an arc from p heading h that turns by `turn` over `length`,
// along its chord: stable for the slightest bend.
glm::vec2 arcPoint(const glm::vec2& p, float h, float turn, float length, float u)
{
    if (!(length > 0.0f)) {
        return p;
    }
    const float half = 0.5f * turn * u / length;
    const float chord = std::abs(half) < 1e-3f ? u * (1.0f - half * half / 6.0f) : u * std::sin(half) / half;
    return p + chord * unit2(h + half);
}

float wrapped(float angle) { return std::remainder(angle, 2.0f * kPi); }

// A bar laid out from a ring (turns counter-clockwise as it is laid, so a bar
// laid toward -sigma turns the other way for the same bend) and the ring after it.
struct Step {
    ChainBar bar;
    float ringHalfLength = 0.0f;

    glm::vec2 ringCentre() const
    {
        return bar.pointAt(bar.length) + ringHalfLength * unit2(bar.endHeading());
    }

    // The underside's points, kShapeSpacing apart on the bar and kRingSpacing on
    // the ring, until visit returns true.
    template <class Visit> void forEachPoint(Visit visit) const
    {
        const int barPieces =
            bar.length > 0.0f ? std::max(2, 2 * int(std::ceil(0.5f * bar.length / kShapeSpacing))) : 0;
        for (int k = 1; k <= barPieces; ++k) {
            if (visit(bar.pointAt(bar.length * float(k) / float(barPieces)))) {
                return;
            }
        }
        const glm::vec2 end = bar.pointAt(bar.length);
        const int ringPieces = std::max(1, int(std::ceil(2.0f * ringHalfLength / kRingSpacing)));
        for (int k = 1; k <= ringPieces; ++k) {
            if (visit(end +
                      (2.0f * ringHalfLength * float(k) / float(ringPieces)) * unit2(bar.endHeading()))) {
                return;
            }
        }
    }
};

// What the chain is laid on: the bone's curve it must keep clear of, and the
// curve its rings' centres land on: where a flat ring pressed onto the curve
// the chain can follow has its middle (over a concave stretch it rests on its
// rims, its middle above the curve).
struct Ground {
    PlaneCurve bone;
    PlaneCurve follow;
};

// How far a line of points (in order, each near the one before) goes through
// the curve: the deepest of them behind it. Points far from the curve keep the
// side of the point before (the first one: outside). The look stops once
// deeper than `enough`.
class Depth {
public:
    Depth(const PlaneCurve& curve, float enough) : m_curve(curve), m_enough(enough) {}

    bool operator()(const glm::vec2& y)
    {
        const std::optional<float> distance = m_curve.signedDistance(y, kNearCurve);
        m_inside = distance ? *distance < 0.0f : m_inside;
        m_deepest = std::max(m_deepest, distance ? -*distance : m_inside ? kNearCurve : 0.0f);
        return m_deepest > m_enough;
    }
    float deepest() const { return m_deepest; }

private:
    const PlaneCurve& m_curve;
    float m_enough;
    bool m_inside = false;
    float m_deepest = 0.0f;
};

float stepDepth(const PlaneCurve& curve, const Step& step, float enough = std::numeric_limits<float>::max())
{
    Depth depth(curve, enough);
    step.forEachPoint(std::ref(depth));
    return depth.deepest();
}

// Clear of the curve to within `touching`.
bool clears(const PlaneCurve& curve, const Step& step, float touching = kTouching)
{
    return stepDepth(curve, step, touching) <= touching;
}

// Where f, rising from lo to hi, is 0 (lo or hi when it is all above or below
// 0): false position, the end that stays halving its value (Illinois).
template <class F> float rootOf(F f, float lo, float hi)
{
    float below = f(lo);
    if (below >= 0.0f) {
        return lo;
    }
    float above = f(hi);
    if (above <= 0.0f) {
        return hi;
    }
    float x = hi;
    for (int k = 0, kept = 0; k < kRootSteps; ++k) {
        x = (lo * above - hi * below) / (above - below);
        const float value = f(x);
        if (std::abs(value) <= kRootHeight || hi - lo <= kRootWidth) {
            return x;
        }
        if (value < 0.0f) {
            lo = x;
            below = value;
            above *= kept < 0 ? 0.5f : 1.0f;
            kept = -1;
        } else {
            hi = x;
            above = value;
            below *= kept > 0 ? 0.5f : 1.0f;
            kept = 1;
        }
    }
    return x;
}

// Bends bar `bar` laid from ring `from` (toward +sigma when side is +1, toward
// -sigma when -1). A bend is given as its total b and its S-part d, both as
// seen toward +sigma: the middle arc follows the bone's own bend where it can
// (within what is left to the ends), the end arcs share the rest, the first
// turning d/2 more and the last d/2 less. No arc bends tighter than the
// plate system allows, and the whole bar no more than its limit.
class BarLayer {
public:
    BarLayer(const Ground& ground, const ChainLayout& layout, std::size_t bar, int side,
             const ChainRing& from, float above)
        : m_ground(ground), m_side(side), m_from(from), m_above(above), m_most(layout.maxBends[bar]),
          m_length(layout.barLengths[bar]), m_ends(std::min(0.25f * m_length, kEndArc)),
          m_bendRadius(layout.bendRadius), m_ringHalfLength(layout.ringHalfLength)
    {
        m_boneMiddle = boneTurnUnderMiddle();
    }

    struct Choice {
        Step step;
        float bend = 0.0f;
        float depth = 0.0f;
    };

    Choice lay() const
    {
        // The ring's centre on the curve...
        float b = rootOf([&](float x) { return height(at(x, 0.0f)); }, -m_most, m_most), d = 0.0f;
        // ...then the ring turned flush with the curve there, its centre kept on it.
        for (int round = 0; round < kFlushRounds; ++round) {
            const std::optional<float> station =
                m_ground.follow.stationNear(at(b, d).ringCentre(), kNearReach);
            if (!station) {
                break;
            }
            const float heading = m_ground.follow.chordHeading(*station, m_ringHalfLength);
            b = std::clamp(float(m_side) * wrapped(heading - m_from.heading), -m_most, m_most);
            const float s = sLimit(b);
            d = rootOf([&](float x) { return height(at(b, x)); }, -s, s);
            if (std::abs(d) >= s) {
                b = rootOf([&](float x) { return height(at(x, d)); }, -m_most, m_most);
            }
        }
        Choice best{at(b, d), b, stepDepth(m_ground.bone, at(b, d))};
        if (best.depth <= kTouching) {
            return best;
        }
        // Through the bone with its centre on the curve: raised, kept flush,
        // until it clears; or, as far raised as it may be, tilted up too.
        const float s = sLimit(b);
        if (std::optional<Choice> raised = raise(best, [&](float w) { return at(b, glm::mix(d, s, w)); })) {
            return *raised;
        }
        const float from = b;
        const auto tilted = [&](float w) {
            const float bend = glm::mix(from, m_most, w);
            return at(bend, sLimit(bend));
        };
        return raise(best, tilted).value_or(best);
    }

    float most() const { return m_most; }

private:
    // Along steps(0) .. steps(1), each higher than the one before: the first
    // that clears the bone (keeping `best` the least deep one seen), if any.
    template <class Steps> std::optional<Choice> raise(Choice& best, Steps steps) const
    {
        float below = 0.0f;
        for (int k = 1; k <= kBendScan; ++k) {
            const float w = float(k) / float(kBendScan);
            const Step step = steps(w);
            // Looked at only as deep as the least deep so far: deeper, it is of no use.
            const float depth = stepDepth(m_ground.bone, step, best.depth);
            if (depth <= kTouching) {
                float lo = below, hi = w;
                for (int h = 0; h < kBendHalvings; ++h) {
                    const float mid = 0.5f * (lo + hi);
                    (clears(m_ground.bone, steps(mid), kRaisedClear) ? hi : lo) = mid;
                }
                const Step cleared = steps(hi);
                return Choice{cleared, bendOf(cleared), stepDepth(m_ground.bone, cleared)};
            }
            if (depth < best.depth) {
                best = {step, bendOf(step), depth};
            }
            below = w;
        }
        return std::nullopt;
    }

    float bendOf(const Step& step) const { return float(m_side) * step.bar.bend(); }

    // The most each arc turns.
    float arcMost(std::size_t k) const { return (k == 1 ? m_length - 2.0f * m_ends : m_ends) / m_bendRadius; }

    // The middle arc's turn at total bend b: the bone's, within what leaves the ends able to make up the
    // rest.
    float middleTurn(float bend) const
    {
        const float ends = arcMost(0) + arcMost(2);
        return std::clamp(std::clamp(m_boneMiddle, bend - ends, bend + ends), -arcMost(1), arcMost(1));
    }

    // The most S-part at total bend b.
    float sLimit(float bend) const
    {
        return std::max(0.0f, arcMost(0) + arcMost(2) - std::abs(bend - middleTurn(bend)));
    }

    // How far the curve the rings follow turns under the middle half of the bar, toward +sigma.
    float boneTurnUnderMiddle() const
    {
        const float out = m_side > 0 ? m_from.heading : m_from.heading + kPi;
        const glm::vec2 pivot = m_from.centre + m_ringHalfLength * unit2(out);
        const std::optional<float> station = m_ground.follow.stationNear(pivot, kNearReach);
        if (!station) {
            return 0.0f;
        }
        const float middle = *station + float(m_side) * 0.5f * m_length,
                    half = 0.5f * (m_length - 2.0f * m_ends);
        const float look = 0.5f * std::max(m_ends, 0.1f * m_length);
        const float turn = wrapped(m_ground.follow.chordHeading(middle + half, look) -
                                   m_ground.follow.chordHeading(middle - half, look));
        return std::clamp(turn, -arcMost(1), arcMost(1));
    }

    Step at(float bend, float sPart) const
    {
        const float out = m_side > 0 ? m_from.heading : m_from.heading + kPi;
        const float middle = middleTurn(bend), rest = bend - middle;
        const float s = std::clamp(sPart, -sLimit(bend), sLimit(bend));
        const float side = float(m_side);
        ChainBar bar{m_from.centre + m_ringHalfLength * unit2(out),
                     out,
                     {side * 0.5f * (rest + s), side * middle, side * 0.5f * (rest - s)},
                     m_length,
                     m_ends};
        return {bar, m_ringHalfLength};
    }

    // Where the ring's centre is over or under where it is aimed, above the
    // curve it follows; far from it, on the side its underside is of the bone.
    float height(const Step& step) const
    {
        if (const std::optional<float> distance =
                m_ground.follow.signedDistance(step.ringCentre(), kNearReach)) {
            return *distance - m_above;
        }
        return clears(m_ground.bone, step) ? kNearReach : -kNearReach;
    }

    const Ground& m_ground;
    int m_side;
    ChainRing m_from;
    float m_above;
    float m_most, m_length, m_ends, m_bendRadius, m_ringHalfLength;
    float m_boneMiddle = 0.0f;
};

// Puts the bar `layer` chose into the chain as bar `bar` and the ring it
// reaches as ring `to` (laid toward -sigma when side is -1: the same bar seen
// from its other end).
void keepBar(Chain& chain, const BarLayer& layer, const BarLayer::Choice& choice, std::size_t bar,
             std::size_t to, int side)
{
    const ChainBar& laid = choice.step.bar;
    chain.atLimit[bar] = std::abs(choice.bend) >= layer.most() * (1.0f - 1e-3f);
    chain.penetration = std::max(chain.penetration, choice.depth);
    chain.bars[bar] = side > 0 ? laid : laid.reversed();
    chain.rings[to] = {choice.step.ringCentre(), side > 0 ? laid.endHeading() : laid.endHeading() - kPi};
}

// The chain laid from ring `first`, put `lift` off the curve it follows at its
// place and tilted by `tilt`. Where a bar cannot clear the bone from the ring it
// leaves (that ring lies too low to leave it clear), the ring is aimed higher
// and the bar that laid it is laid again; the first ring is lifted instead.
// Its penetration is looked at only until past `enough`.
Chain drape(const Ground& ground, const ChainLayout& layout, std::size_t first, float lift, float tilt,
            float enough = std::numeric_limits<float>::max())
{
    const std::size_t n = layout.holeOffsets.size();
    const float R = layout.ringHalfLength;
    const float at = layout.middleSigma + layout.holeOffsets[first];
    const float heading = ground.follow.chordHeading(at, R);
    std::vector<float> above(n, 0.0f); // how far each ring is aimed above the curve it follows
    Chain chain;
    for (int restart = 0;; ++restart) {
        chain = Chain{std::vector<ChainRing>(n), std::vector<ChainBar>(n - 1), std::vector<char>(n - 1, 0),
                      0.0f, std::nullopt};
        ChainRing& start = chain.rings[first];
        start = {ground.follow.pointAt(at) + lift * leftOf(unit2(heading)), heading + tilt};
        const ChainBar flat{start.centre - R * unit2(start.heading), start.heading, {}, 0.0f, 0.0f};
        chain.penetration = stepDepth(ground.bone, Step{flat, R});
        if (chain.penetration > kTouching && restart < kBackSteps) {
            lift += chain.penetration + kRaisedClear;
            continue;
        }
        // Lays one side outward; false when the first ring must be lifted first.
        const auto laySide = [&](int side) {
            int backSteps = 0;
            for (std::size_t i = first; side > 0 ? i + 1 < n : i > 0;) {
                const std::size_t bar = side > 0 ? i : i - 1, to = side > 0 ? i + 1 : i - 1;
                const BarLayer layer(ground, layout, bar, side, chain.rings[i], above[to]);
                const BarLayer::Choice choice = layer.lay();
                if (choice.depth > kTouching && backSteps < kBackSteps && restart < kBackSteps) {
                    ++backSteps;
                    if (i == first) {
                        lift += choice.depth + kRaisedClear;
                        return false;
                    }
                    above[i] += choice.depth + kRaisedClear;
                    i = side > 0 ? i - 1 : i + 1;
                    continue;
                }
                keepBar(chain, layer, choice, bar, to, side);
                if (chain.penetration > enough) {
                    return true;
                }
                i = to;
            }
            return true;
        };
        if (laySide(1) && laySide(-1)) {
            return chain;
        }
    }
}

// The chain laid outward from its first ring, held where it is: each bar in
// turn, stepping back to aim a ring higher where the bar after it cannot
// clear the bone. Where the first bar cannot clear it from the held ring, the
// bar is laid as clear as it gets, and how far the held ring would have to
// rise is kept.
Chain drapeFrom(const Ground& ground, const ChainLayout& layout, const ChainRing& held)
{
    const std::size_t n = layout.holeOffsets.size();
    const float R = layout.ringHalfLength;
    std::vector<float> above = layout.aimAbove;
    above.resize(n, 0.0f);
    Chain chain{std::vector<ChainRing>(n), std::vector<ChainBar>(n - 1), std::vector<char>(n - 1, 0), 0.0f,
                std::nullopt};
    chain.rings[0] = held;
    const ChainBar flat{held.centre - R * unit2(held.heading), held.heading, {}, 0.0f, 0.0f};
    chain.penetration = stepDepth(ground.bone, Step{flat, R});
    chain.riseNeeded = chain.penetration > kTouching ? chain.penetration + kRaisedClear : 0.0f;
    int backSteps = 0;
    for (std::size_t i = 0; i + 1 < n;) {
        const BarLayer layer(ground, layout, i, 1, chain.rings[i], above[i + 1]);
        const BarLayer::Choice choice = layer.lay();
        if (choice.depth > kTouching && backSteps < kBackSteps) {
            ++backSteps;
            if (i == 0) {
                chain.riseNeeded = std::max(chain.riseNeeded, choice.depth + kRaisedClear);
            } else {
                above[i] += choice.depth + kRaisedClear;
                --i;
                continue;
            }
        }
        keepBar(chain, layer, choice, i, i + 1, 1);
        ++i;
    }
    return chain;
}

// How far the rings' centres stand off the bone, as one number to make small.
float standOff(const PlaneCurve& bone, const Chain& chain)
{
    float sum = 0.0f;
    for (const ChainRing& ring : chain.rings) {
        const float gap = std::max(0.0f, bone.signedDistance(ring.centre, kFarReach).value_or(kFarReach));
        sum += gap * gap;
    }
    return sum;
}

// The chain at `tilt` lifted as little as clears the bone, if any lift up to
// kMostLift does. Clearing need not grow with the lift (lifted far, the chain
// bends back down to the bone and meets the corner again), so lifts are tried
// from the least, doubling, before the first that clears is narrowed down.
std::optional<Chain> lowestClear(const Ground& ground, const ChainLayout& layout, std::size_t first,
                                 float tilt)
{
    float below = 0.0f;
    for (float lift = kLeastLift; lift <= kMostLift; lift *= 2.0f) {
        Chain high = drape(ground, layout, first, lift, tilt, kTouching);
        if (high.penetration > kTouching) {
            below = lift;
            continue;
        }
        float lo = below, hi = lift;
        for (int k = 0; k < kLiftHalvings; ++k) {
            const float mid = 0.5f * (lo + hi);
            Chain tried = drape(ground, layout, first, mid, tilt, kTouching);
            if (tried.penetration <= kTouching) {
                hi = mid;
                high = std::move(tried);
            } else {
                lo = mid;
            }
        }
        return high;
    }
    return std::nullopt;
}

} // namespace

glm::vec2 ChainBar::pointAt(float u) const
{
    glm::vec2 at = pivot;
    float h = heading, along = 0.0f;
    for (std::size_t k = 0; k < turns.size(); ++k) {
        const float piece = arcLength(k);
        if (u <= along + piece || k + 1 == turns.size()) {
            return arcPoint(at, h, turns[k], piece, std::min(u - along, piece));
        }
        at = arcPoint(at, h, turns[k], piece, piece);
        h += turns[k];
        along += piece;
    }
    return at;
}

float ChainBar::headingAt(float u) const
{
    float h = heading, along = 0.0f;
    for (std::size_t k = 0; k < turns.size(); ++k) {
        const float piece = arcLength(k);
        if (piece > 0.0f) {
            h += turns[k] * std::clamp((u - along) / piece, 0.0f, 1.0f);
        }
        along += piece;
    }
    return h;
}

ChainBar ChainBar::reversed() const
{
    return {pointAt(length), endHeading() + kPi, {-turns[2], -turns[1], -turns[0]}, length, endLength};
}

float maxBarBend(float length, float minRadius, float radiusMargin, float ringHalfLength, float shortestPitch)
{
    // However the bar's turn b is spread, its rings' centres stay at least as
    // far apart as when it all turns at its middle: 2 (R + L / 2) cos(b / 2).
    const float reach = 2.0f * ringHalfLength + length;
    const float byPitch = shortestPitch < reach ? 2.0f * std::acos(shortestPitch / reach) : 0.0f;
    return std::min(length / (minRadius * (1.0f + radiusMargin)), byPitch);
}

namespace {

Ground groundOf(const DevelopedCurve& curve, const std::vector<float>& sigma, const ChainLayout& layout)
{
    PlaneCurve bone = runOn(PlaneCurve(curve.q, curve.nu, sigma), kRunOn, kRunOnSpacing);
    PlaneCurve follow =
        flatPieceMiddles(closedWith(bone, layout.followRadius, kShapeSpacing), layout.ringHalfLength);
    return Ground{std::move(bone), std::move(follow)};
}

} // namespace

Chain layChainFrom(const DevelopedCurve& curve, const std::vector<float>& sigma, const ChainLayout& layout,
                   const ChainRing& held)
{
    return drapeFrom(groundOf(curve, sigma, layout), layout, held);
}

Chain layChain(const DevelopedCurve& curve, const std::vector<float>& sigma, const ChainLayout& layout,
               std::optional<float> tilt)
{
    const Ground ground = groundOf(curve, sigma, layout);
    const std::size_t first = firstLaidRing(layout.holeOffsets.size());
    Chain laid = drape(ground, layout, first, 0.0f, 0.0f);
    if (laid.penetration <= kTouching) {
        return laid;
    }
    // It cannot follow the bone: of the tilts of the first ring, the one whose
    // lowest clear lift leaves the rings nearest the bone.
    std::optional<Chain> best;
    float bestCost = 0.0f, bestTilt = 0.0f;
    const auto consider = [&](float tilt) {
        if (std::optional<Chain> chain = lowestClear(ground, layout, first, tilt)) {
            const float cost = standOff(ground.bone, *chain);
            if (!best || cost < bestCost) {
                best = std::move(chain);
                bestCost = cost;
                bestTilt = tilt;
            }
        }
    };
    if (tilt) {
        consider(*tilt);
        if (best) {
            best->tilt = bestTilt;
            return *best;
        }
    }
    const float step = 2.0f * kMostTilt / float(kTiltScan - 1);
    for (int k = 0; k < kTiltScan; ++k) {
        consider(-kMostTilt + step * float(k));
    }
    for (float width = 0.5f * step; best && width > 0.5f * step / float(1 << kTiltHalvings); width *= 0.5f) {
        const float around = bestTilt;
        consider(around - width);
        consider(around + width);
    }
    // None clears: laid as it was, through the bone where it cannot follow.
    if (!best) {
        return laid;
    }
    best->tilt = bestTilt;
    return *best;
}

} // namespace platefit
