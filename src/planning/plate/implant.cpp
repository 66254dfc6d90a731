// The implant builder: the plate's chain is laid in the centreline's section
// plane, each of its rings carried back onto the bone by the frame of the
// centreline where it stands, its element mesh turned there with quaternions
// (normal first, then the port direction), and joined by bent bars whose
// rectangular sections share the rings' port vertices, so each plate is one
// closed shell.
#include "planning/plate/implant.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>
#include <string>

#include <glm/gtc/quaternion.hpp>

#include "core/number_text.h"
#include "mesh/unit_vector.h"
#include "planning/catalog/catalog_rings.h"
#include "planning/plate/chain_on_bone.h"
#include "planning/plate/detail/shell_parts.h"
#include "planning/plate/plate_centreline.h"

namespace platefit {

namespace {

// The centreline's arc length of the plate's middle, or why the plate cannot be built.
Expected<float> checkBaseline(const PlateSpec& plate, const Baseline& baseline,
                              const std::vector<CentrelinePoint>& centreline)
{
    const std::string cannot = "cannot build " + plate.id + ": ";
    if (!baseline.complete()) {
        return fail(cannot + baseline.problem);
    }
    const std::vector<BaselineSample>& samples = baseline.samples;
    if (samples.size() < 2 || centreline.size() < 2) {
        return fail(cannot + "the baseline has fewer than two samples");
    }
    for (std::size_t k = 1; k < samples.size(); ++k) {
        if (!(samples[k].s > samples[k - 1].s)) {
            return fail(cannot + "baseline samples are not ordered by arc length");
        }
    }
    const float middle = sigmaOfS(centreline, baseline.shift);
    const float half = 0.5f * plate.overallLength();
    constexpr float slack = 1e-3f; // mm; arc lengths are summed in float
    const float from = centreline.front().sigma - middle, to = centreline.back().sigma - middle;
    if (from > -half + slack || to < half - slack) {
        return fail(cannot + "the baseline covers " + fixedText(from, 1) + " to " + fixedText(to, 1) +
                    " mm but the plate is shorter than needed: it spans " + fixedText(-half, 1) + " to " +
                    fixedText(half, 1) + " mm");
    }
    return middle;
}

// A placed ring: its pose, its frame at the underside's centre along the
// plate, and the sections of its ports toward -s and +s.
struct PlacedRing {
    RingPose pose;
    BarFrame frame;
    std::optional<Section> towardMinus;
    std::optional<Section> towardPlus;
};

// The ring's mesh into the shell at its pose, its underside vertices, its ports.
Expected<PlacedRing> placeRing(const PlateSpec& plate, const RingElement& element, const RingPose& pose,
                               const glm::vec3& along, float sigma, const LiftProfile& lift, Implant& implant)
{
    PlacedRing ring{pose, {pose.centre, pose.normal, along, sigma}, std::nullopt, std::nullopt};
    const glm::quat rotation = ringRotation(pose);
    TriMesh& shell = implant.shell;
    const auto base = static_cast<std::uint32_t>(shell.positions.size());
    for (std::size_t v = 0; v < element.mesh.positions.size(); ++v) {
        const glm::vec3 p = pose.centre + rotation * element.mesh.positions[v];
        shell.positions.push_back(p);
        if (std::abs(element.mesh.positions[v].y) < 1e-5f) {
            const float at = sigma + glm::dot(p - pose.centre, along);
            implant.underside.push_back({base + std::uint32_t(v), -pose.normal, at, 0, lift.at(at)});
        }
    }
    for (const glm::uvec3& t : element.mesh.triangles) {
        shell.triangles.push_back(t + glm::uvec3(base));
    }
    for (const RingPort& port : element.ports) {
        Expected<Section> section = portSection(shell, port, base, ring.frame, plate.thickness);
        if (!section) {
            return fail(section.error());
        }
        const bool plus = glm::dot(rotation * port.direction, along) > 0.0f;
        (plus ? ring.towardPlus : ring.towardMinus) = *section;
    }
    return ring;
}

// A ring's port as a bar's end: its bottom middle, its ring's normal and
// direction, and where along the centreline it is.
BarFrame portEnd(const TriMesh& shell, const Section& section, const PlacedRing& ring, float sigma)
{
    const glm::vec3 bottomMiddle = 0.5f * (shell.positions[section[0]] + shell.positions[section[1]]);
    return {bottomMiddle, ring.frame.n, ring.frame.t, sigma};
}

// The bridge from one ring's +s port to the next one's -s port, along the bar
// its chain laid.
ImplantBridge planBridge(const PlateSpec& plate, const TriMesh& shell, const PlacedRing& from,
                         const PlacedRing& to, const BarOnBone& bar)
{
    const float reach = 0.5f * plate.ringOuterDiameter; // a port's distance from its ring's centre
    ImplantBridge bridge{
        {portEnd(shell, *from.towardPlus, from, from.frame.sigma + reach)}, bar.atLimit, bar.boneTurnDeg};
    bridge.frames.insert(bridge.frames.end(), bar.frames.begin(), bar.frames.end());
    bridge.frames.push_back(portEnd(shell, *to.towardMinus, to, to.frame.sigma - reach));
    return bridge;
}

// The bridge's sections into the shell, joined to the two rings' ports.
void addBridge(const PlateSpec& plate, const ImplantBridge& bridge, const PlacedRing& from,
               const PlacedRing& to, const LiftProfile& lift, Implant& implant)
{
    TriMesh& shell = implant.shell;
    Section previous = *from.towardPlus;
    for (std::size_t k = 1; k + 1 < bridge.frames.size(); ++k) {
        const BarFrame& frame = bridge.frames[k];
        const Section section = addSection(shell, frame, 0.5f * plate.barWidth, plate.thickness);
        joinSections(shell, previous, section);
        for (const std::uint32_t bottom : {section[0], section[1]}) {
            implant.underside.push_back({bottom, -frame.n, frame.sigma, 0, lift.at(frame.sigma)});
        }
        previous = section;
    }
    joinSections(shell, previous, *to.towardMinus);
}

// The compression bend along the centreline: an arch from the end rings'
// inner rims (where the plate leaves the bone) up to `offset` at its place (a
// fracture's crossing, or the plate's middle), sampled every kArchStep; the
// end rings lie flat on the bone beyond. Each side is two parabolas, flat at
// both ends: bent as evenly as it can be (4 offset / width^2), so that a
// plate whose chain follows circles of its follow radius follows it.
LiftProfile compressionProfile(const PlateSpec& plate, float middle, float offset, float at)
{
    constexpr float kArchStep = 0.25f; // mm
    const std::vector<float> holes = plate.holeOffsets();
    const float R = 0.5f * plate.ringOuterDiameter;
    const float lo = middle + holes.front() + R, hi = middle + holes.back() - R;
    if (!(offset > 0.0f) || !(hi - lo > 2.0f * kArchStep)) {
        return {};
    }
    at = std::clamp(at, lo + kArchStep, hi - kArchStep);
    LiftProfile lift;
    for (float sigma = lo; sigma < hi; sigma += kArchStep) {
        // t from 0 at the rim to 1 at the top.
        const float t = sigma < at ? (sigma - lo) / (at - lo) : (hi - sigma) / (hi - at);
        const float rise = t < 0.5f ? 2.0f * t * t : 1.0f - 2.0f * (1.0f - t) * (1.0f - t);
        lift.knots.push_back({sigma, offset * rise});
    }
    lift.knots.push_back({hi, 0.0f});
    return lift;
}

// How far the laid chain's underside stands above the centreline at sigma:
// at its ring centre or bar frame nearest there.
float heightAt(const ChainOnBone& chain, const std::vector<CentrelinePoint>& centreline, float sigma)
{
    glm::vec3 nearest = chain.rings.front().centre;
    float best = std::abs(chain.rings.front().sigma - sigma);
    const auto consider = [&](const glm::vec3& p, float at) {
        if (std::abs(at - sigma) < best) {
            best = std::abs(at - sigma);
            nearest = p;
        }
    };
    for (const RingOnBone& ring : chain.rings) {
        consider(ring.centre, ring.sigma);
    }
    for (const BarOnBone& bar : chain.bars) {
        for (const BarFrame& frame : bar.frames) {
            consider(frame.p, frame.sigma);
        }
    }
    const CentrelinePoint under = centrelineAt(centreline, sigma);
    return glm::dot(nearest - under.p, under.n);
}

// The chain laid with its compression bend: the arch's height set so that
// the underside at the bend's place stands its offset off the bone (flat rings
// on a convex arch stand a little above it at their ends).
ChainOnBone layCompressed(const PlateSpec& plate, const std::vector<CentrelinePoint>& centreline,
                          float middle, const Surface* surface, const CompressionBend& bend,
                          LiftProfile& lift)
{
    const float at = bend.atS ? sigmaOfS(centreline, *bend.atS) : middle;
    lift = compressionProfile(plate, middle, bend.offsetMm, at);
    ChainOnBone chain = layOnBone(plate, centreline, middle, surface, lift);
    if (lift.knots.empty()) {
        return chain;
    }
    const float reached = heightAt(chain, centreline, at);
    if (reached > 0.5f * bend.offsetMm && std::abs(reached - bend.offsetMm) > 0.01f) {
        lift = compressionProfile(plate, middle, bend.offsetMm * bend.offsetMm / reached, at);
        chain = layOnBone(plate, centreline, middle, surface, lift);
    }
    return chain;
}

Expected<Implant> build(const PlateSpec& plate, const RingSet& rings, const Baseline& baseline,
                        const Surface* surface, const CompressionBend& bend)
{
    Implant implant;
    implant.centreline = baseline.centreline.empty() ? closePath(baseline, plate.system.minBendRadius,
                                                                 surface, 0.5f * plate.ringOuterDiameter)
                                                     : baseline.centreline;
    const Expected<float> middle = checkBaseline(plate, baseline, implant.centreline);
    if (!middle) {
        return fail(middle.error());
    }
    if (Status fits = checkRingsFit(plate, rings); !fits) {
        return fail(fits.error());
    }
    const std::size_t holes = std::size_t(plate.holes());
    // An end ring at each end, middle rings between.
    const auto elementAt = [&](std::size_t i) -> const RingElement& {
        return i == 0 || i + 1 == holes ? rings.end : rings.middle;
    };
    std::size_t ringVertices = 0, ringTriangles = 0;
    for (std::size_t i = 0; i < holes; ++i) {
        ringVertices += elementAt(i).mesh.positions.size();
        ringTriangles += elementAt(i).mesh.triangles.size();
    }
    implant.shell.positions.reserve(ringVertices);
    implant.shell.triangles.reserve(ringTriangles);

    LiftProfile lift;
    const ChainOnBone chain = layCompressed(plate, implant.centreline, *middle, surface, bend, lift);
    std::vector<PlacedRing> placed;
    for (std::size_t i = 0; i < holes; ++i) {
        const RingOnBone& at = chain.rings[i];
        // An end ring's one port (-Z) faces the plate's centre: at the first ring that is +s.
        const RingPose pose{at.centre, at.normal, i == 0 ? -at.direction : at.direction};
        Expected<PlacedRing> ring =
            placeRing(plate, elementAt(i), pose, at.direction, at.sigma, lift, implant);
        if (!ring) {
            return fail(ring.error());
        }
        implant.rings.push_back({at.centre, at.normal, at.direction, -at.normal,
                                 sOfSigma(implant.centreline, at.sigma), at.sigma, at.lift,
                                 lift.at(at.sigma)});
        placed.push_back(*ring);
    }
    // The bridges are planned first, so that the shell grows once for all of them.
    std::size_t frames = 0;
    for (std::size_t i = 0; i + 1 < placed.size(); ++i) {
        if (!placed[i].towardPlus || !placed[i + 1].towardMinus) {
            return fail("the ring elements have no ports facing each other along the plate");
        }
        implant.bridges.push_back(planBridge(plate, implant.shell, placed[i], placed[i + 1], chain.bars[i]));
        implant.bridges.back().from = int(i);
        implant.bridges.back().to = int(i) + 1;
        frames += implant.bridges.back().frames.size();
    }
    // Four vertices a section; eight triangles between two.
    implant.shell.positions.reserve(ringVertices + 4 * frames);
    implant.shell.triangles.reserve(ringTriangles + 8 * frames);
    for (std::size_t i = 0; i < implant.bridges.size(); ++i) {
        addBridge(plate, implant.bridges[i], placed[i], placed[i + 1], lift, implant);
    }
    // The hole pattern's middle: the middle ring, or the middle of the bridge between the middle two.
    implant.middle =
        holes % 2 == 1
            ? implant.rings[holes / 2].centre
            : implant.bridges[holes / 2 - 1].frames[implant.bridges[holes / 2 - 1].frames.size() / 2].p;
    computeVertexNormals(implant.shell);
    return implant;
}

} // namespace

Expected<Implant> buildImplant(const PlateSpec& plate, const RingSet& rings, const Baseline& baseline)
{
    return build(plate, rings, baseline, nullptr, {});
}

Expected<Implant> buildImplant(const PlateSpec& plate, const RingSet& rings, const Baseline& baseline,
                               const Surface& surface, const CompressionBend& bend)
{
    return build(plate, rings, baseline, &surface, bend);
}

} // namespace platefit
