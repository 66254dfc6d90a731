// A plate's footprint (see plate_footprint.h).
#include "planning/template/plate_footprint.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "mesh/unit_vector.h"

namespace platefit {

namespace {

// 1 / sqrt(3), a little less, and a slack far above rounding (mm): the bound
// on a strip's distance stays below it.
constexpr float kInverseSqrt3 = 0.577f;
constexpr float kBoundSlackMm = 1e-3f;

// From a point's distance across a disc or strip (beyond its edge) and along its normal.
float footprintDistance(float across, float along)
{
    const float deeper = std::max(0.0f, std::abs(along) - kFootprintDepthMm);
    return std::sqrt(across * across + deeper * deeper);
}

float discDistance(const FootprintDisc& disc, const glm::vec3& p)
{
    const glm::vec3 w = p - disc.centre;
    const float along = glm::dot(w, disc.normal);
    const float radial = glm::length(w - along * disc.normal);
    return footprintDistance(std::max(0.0f, radial - disc.radius), along);
}

float stripDistance(const FootprintStrip& strip, const glm::vec3& p)
{
    const glm::vec3 axis = strip.to - strip.from;
    const float squared = glm::dot(axis, axis);
    const float t = squared > 0.0f ? std::clamp(glm::dot(p - strip.from, axis) / squared, 0.0f, 1.0f) : 0.0f;
    const glm::vec3 w = p - (strip.from + t * axis);
    const float across = glm::dot(w, strip.lateral);
    const float along = glm::dot(w, strip.normal);
    const float outside = std::max(0.0f, std::abs(across) - strip.halfWidth);
    // Beyond the segment's ends (where a bar meets its ring) the rest is along the bar.
    const glm::vec3 beyond = w - across * strip.lateral - along * strip.normal;
    return footprintDistance(std::sqrt(outside * outside + glm::dot(beyond, beyond)), along);
}

} // namespace

float PlateFootprint::discsDistance(const glm::vec3& p) const
{
    float nearest = std::numeric_limits<float>::infinity();
    for (const FootprintDisc& disc : discs) {
        nearest = std::min(nearest, discDistance(disc, p));
    }
    return nearest;
}

float PlateFootprint::distance(const glm::vec3& p) const
{
    float nearest = discsDistance(p);
    for (const FootprintStrip& strip : strips) {
        // A strip no nearer than its bound below is passed over: the point is
        // |w| from its segment, at most halfWidth + kFootprintDepthMm + sqrt(3)
        // times its distance (the three parts of stripDistance, each at most it).
        const glm::vec3 middle = 0.5f * (strip.from + strip.to);
        const float fromSegment = glm::length(p - middle) - 0.5f * glm::length(strip.to - strip.from);
        if ((fromSegment - strip.halfWidth - kFootprintDepthMm) * kInverseSqrt3 - kBoundSlackMm > nearest) {
            continue;
        }
        nearest = std::min(nearest, stripDistance(strip, p));
    }
    return nearest;
}

PlateFootprint plateFootprint(const PlateSpec& plate, const Implant& implant)
{
    PlateFootprint footprint;
    footprint.middle = implant.middle;
    const float radius = 0.5f * plate.ringOuterDiameter;
    auto reachTo = [&](const glm::vec3& p, float beyond) {
        footprint.reach = std::max(footprint.reach, glm::length(p - footprint.middle) + beyond);
    };
    for (const auto* group : {&implant.rings, &implant.nodes}) {
        for (const ImplantRing& ring : *group) {
            footprint.discs.push_back({ring.centre, ring.normal, radius});
            reachTo(ring.centre, radius);
        }
    }
    for (const ImplantBridge& bridge : implant.bridges) {
        for (std::size_t i = 0; i + 1 < bridge.frames.size(); ++i) {
            const BarFrame& a = bridge.frames[i];
            const BarFrame& b = bridge.frames[i + 1];
            const glm::vec3 normal = unitOr(a.n + b.n, a.n);
            const glm::vec3 lateral = unitOr(a.lateral() + b.lateral(), a.lateral());
            footprint.strips.push_back({a.p, b.p, normal, lateral, 0.5f * plate.barWidth});
            reachTo(a.p, 0.5f * plate.barWidth);
            reachTo(b.p, 0.5f * plate.barWidth);
        }
    }
    return footprint;
}

} // namespace platefit
