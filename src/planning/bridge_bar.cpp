// Bending a bridge: offsets from the centreline that take it from port to port
// (a cubic Hermite blend of the ports' offsets and of their tangents' turn from
// the centreline's), then raises measured by rays through the bar's underside.
#include "planning/bridge_bar.h"

#include <algorithm>
#include <cmath>

#include "planning/plate_centreline.h"
#include "planning/ring_rest.h"

namespace platefit {

namespace {

// Frames this close to a port's plane would make sliver triangles.
constexpr float kPortMargin = 0.05f;
// A bar this little in the bone is clear of it (float rounding of the rays).
constexpr float kClear = 0.002f;
// Raises are measured again after each round: the bar has moved under the rays.
constexpr int kClearingRounds = 3;
// A raise right at a port (where the bump cannot reach) spreads over this much of the bar.
constexpr float kSpread = 0.5f;

glm::vec3 unitOr(const glm::vec3& v, const glm::vec3& fallback)
{
    const float length = glm::length(v);
    return length > 1e-9f ? v / length : fallback;
}

// The smooth raise that keeps a bar's ends where they are: 1 in the middle,
// value and slope 0 at both ends.
float bump(float u)
{
    const float b = 4.0f * u * (1.0f - u);
    return b * b;
}

// Tangents from the neighbours (the ports at the ends), normals made perpendicular.
void orthonormalise(std::vector<BarFrame>& frames, const BarEnd& from, const BarEnd& to)
{
    for (std::size_t k = 0; k < frames.size(); ++k) {
        const glm::vec3 before = k == 0 ? from.p : frames[k - 1].p;
        const glm::vec3 after = k + 1 == frames.size() ? to.p : frames[k + 1].p;
        const glm::vec3 n = frames[k].n;
        frames[k].t = unitOr(after - before, from.t);
        frames[k].n = unitOr(n - glm::dot(n, frames[k].t) * frames[k].t, n);
    }
}

// How far the bone rises into the bar's underside at a frame: across its width.
float riseUnder(const Surface& surface, const PlateSpec& plate, const BarFrame& frame)
{
    const glm::vec3 lateral = frame.lateral();
    float rise = 0.0f;
    for (const float across : {-0.5f, 0.0f, 0.5f}) {
        const glm::vec3 point = frame.p + across * plate.barWidth * lateral;
        rise = std::max(rise, boneRise(surface, point, frame.n, plate.thickness + 0.5f, 0.0f).value_or(0.0f));
    }
    return rise;
}

// Raises the frames at parameters u clear of the bone; returns the largest raise.
float clearBone(const Surface& surface, const PlateSpec& plate, const std::vector<float>& u,
                std::vector<BarFrame>& frames, const BarEnd& from, const BarEnd& to, float length)
{
    float raised = 0.0f;
    for (int round = 0; round < kClearingRounds; ++round) {
        std::vector<float> rise(frames.size());
        float worst = 0.0f;
        for (std::size_t k = 0; k < frames.size(); ++k) {
            rise[k] = riseUnder(surface, plate, frames[k]);
            worst = std::max(worst, rise[k]);
        }
        if (worst <= kClear) {
            break;
        }
        // One bump for the middle of the bar...
        float amplitude = 0.0f;
        for (std::size_t k = 0; k < frames.size(); ++k) {
            if (bump(u[k]) >= 0.25f) {
                amplitude = std::max(amplitude, rise[k] / bump(u[k]));
            }
        }
        // ...and what it leaves near the ports, spread to the neighbours.
        std::vector<float> left(frames.size());
        for (std::size_t k = 0; k < frames.size(); ++k) {
            left[k] = std::max(0.0f, rise[k] - amplitude * bump(u[k]));
        }
        for (std::size_t k = 0; k < frames.size(); ++k) {
            float spread = 0.0f;
            for (std::size_t j = 0; j < frames.size(); ++j) {
                const float reach = 1.0f - std::abs(u[j] - u[k]) * length / kSpread;
                spread = std::max(spread, left[j] * std::max(0.0f, reach));
            }
            const float up = amplitude * bump(u[k]) + spread + (rise[k] > kClear ? kClear : 0.0f);
            frames[k].p += up * frames[k].n;
            raised = std::max(raised, up);
        }
        orthonormalise(frames, from, to);
    }
    return raised;
}

} // namespace

Bar bendBar(const Surface* surface, const PlateSpec& plate, const std::vector<CentrelinePoint>& centreline,
            const BarEnd& from, const BarEnd& to)
{
    Bar bar;
    const float length = to.sigma - from.sigma;
    if (!(length > 2.0f * kPortMargin)) {
        return bar;
    }
    // Each port's offset from the centreline and its turn from the centreline's
    // direction fade out over a blend as long as the plate's bend radius (half the
    // bar at most): a long bar is bent onto the bone right after its rings.
    const float blend = std::min(0.5f * length, plate.system.minBendRadius);
    struct Fade {
        glm::vec3 offset, turn, normal;
    };
    const auto fadeOf = [&](const BarEnd& end, float sign) {
        const CentrelinePoint c = centrelineAt(centreline, end.sigma);
        return Fade{end.p - c.p, sign * blend * (end.t - c.t), end.n - c.n};
    };
    const Fade fromFade = fadeOf(from, 1.0f), toFade = fadeOf(to, -1.0f);
    // At distance x from its port (0..blend): value 1 and slope 1 (per blend) at the port, both 0 at the
    // blend's end.
    const auto faded = [&](const Fade& fade, float x, glm::vec3& offset, glm::vec3& normal) {
        if (x >= blend) {
            return;
        }
        const float v = x / blend, v2 = v * v, v3 = v2 * v;
        offset += (2.0f * v3 - 3.0f * v2 + 1.0f) * fade.offset + (v3 - 2.0f * v2 + v) * fade.turn;
        normal += (2.0f * v3 - 3.0f * v2 + 1.0f) * fade.normal;
    };
    // The centreline's own points (its creases included), no farther apart than it keeps them.
    std::vector<float> u;
    for (const CentrelinePoint& point : centreline) {
        if (point.sigma > from.sigma + kPortMargin && point.sigma < to.sigma - kPortMargin) {
            const float x = point.sigma - from.sigma;
            glm::vec3 offset(0.0f), normal = point.n;
            faded(fromFade, x, offset, normal);
            faded(toFade, length - x, offset, normal);
            bar.frames.push_back({point.p + offset, unitOr(normal, point.n), point.t, point.sigma});
            u.push_back(x / length);
        }
    }
    orthonormalise(bar.frames, from, to);
    if (surface) {
        bar.raised = clearBone(*surface, plate, u, bar.frames, from, to, length);
    }
    return bar;
}

} // namespace platefit
