// The implant builder: ring elements placed by arc length along the plate's
// centreline, turned with quaternions (normal first, then the port direction)
// and rested on the bone, joined by bent bars whose rectangular sections share
// the rings' port vertices, so each plate is one closed shell.
#include "planning/implant.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <optional>
#include <string>

#include "planning/catalog_rings.h"
#include "planning/plate_centreline.h"
#include "planning/ring_rest.h"

namespace platefit {

namespace {

// A bridge's cross-section as four shell vertices: bottom -L, bottom +L, top +L,
// top -L, with L = t x n. Joining two in this order faces the tube outward.
using Section = std::array<std::uint32_t, 4>;

// Sorts a placed port's four vertices into the Section order of the bridge
// running along frame.t.
Expected<Section> portSection(const TriMesh& shell, const RingPort& port, std::uint32_t base,
                              const BarFrame& frame, float thickness)
{
    Section section{};
    std::array<bool, 4> filled{};
    for (std::uint32_t v : port.loop) {
        const glm::vec3 offset = shell.positions[base + v] - frame.p;
        const bool top = glm::dot(offset, frame.n) > 0.5f * thickness;
        const bool plus = glm::dot(offset, frame.lateral()) > 0.0f;
        const int slot = top ? (plus ? 2 : 3) : (plus ? 1 : 0);
        if (filled[slot]) {
            return fail("ring port '" + port.name + "' is not a bar-width x thickness rectangle");
        }
        filled[slot] = true;
        section[slot] = base + v;
    }
    return section;
}

Section addSection(TriMesh& shell, const BarFrame& frame, float halfWidth, float thickness)
{
    const auto first = static_cast<std::uint32_t>(shell.positions.size());
    const glm::vec3 side = halfWidth * frame.lateral();
    const glm::vec3 up = thickness * frame.n;
    shell.positions.insert(shell.positions.end(),
                           {frame.p - side, frame.p + side, frame.p + side + up, frame.p - side + up});
    return {first, first + 1, first + 2, first + 3};
}

void joinSections(TriMesh& shell, const Section& a, const Section& b)
{
    for (int m = 0; m < 4; ++m) {
        const int next = (m + 1) % 4;
        shell.triangles.push_back({a[m], b[m], b[next]});
        shell.triangles.push_back({a[m], b[next], a[next]});
    }
}

// A placed ring: its pose and the sections of its ports toward -s and +s.
struct PlacedRing {
    RingPose pose;
    BarFrame frame; // at the underside's centre, along the plate
    std::optional<Section> towardMinus;
    std::optional<Section> towardPlus;
};

std::string millimetres(float value)
{
    char text[32];
    std::snprintf(text, sizeof text, "%.1f", value);
    return text;
}

// The centreline's arc length of the plate's middle, or why the plate cannot be built.
Expected<float> checkBaseline(const PlateSpec& plate, const Baseline& baseline,
                              const std::vector<CentrelinePoint>& centreline)
{
    const std::string cannot = "cannot build " + plate.article + ": ";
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
        return fail(cannot + "the baseline covers " + millimetres(from) + " to " + millimetres(to) +
                    " mm but the plate is shorter than needed: it spans " + millimetres(-half) + " to " +
                    millimetres(half) + " mm");
    }
    return middle;
}

// Places ring `index` of the plate at centreline arc length sigma: its mesh into
// the shell, its underside vertices, its ports.
Expected<PlacedRing> placeRing(const PlateSpec& plate, const RingElement& element, const Surface* surface,
                               const std::vector<CentrelinePoint>& centreline, float sigma, bool first,
                               Implant& implant)
{
    const CentrelinePoint at = centrelineAt(centreline, sigma);
    // An end ring's one port (-Z) faces the plate's centre: at the first ring
    // that is +s, so its local +Z turns to -s.
    RingPose pose = ringPose(at, first ? -at.t : at.t);
    if (surface) {
        pose = restOnBone(*surface, plate, footprintPoints(element, plate), pose);
    } else {
        pose.boneUnder = true; // the baseline is all the bone there is, and the ring is on it
    }
    const glm::vec3 along = first ? -pose.forward : pose.forward;
    PlacedRing ring{pose, {pose.center, pose.normal, along, sigma}, std::nullopt, std::nullopt};
    TriMesh& shell = implant.shell;
    const auto base = static_cast<std::uint32_t>(shell.positions.size());
    for (std::size_t v = 0; v < element.mesh.positions.size(); ++v) {
        const glm::vec3 p = pose.center + pose.rotation * element.mesh.positions[v];
        shell.positions.push_back(p);
        if (std::abs(element.mesh.positions[v].y) < 1e-5f) {
            implant.underside.push_back(
                {base + std::uint32_t(v), -pose.normal, sigma + glm::dot(p - pose.center, along)});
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
        const bool plus = glm::dot(pose.rotation * port.direction, along) > 0.0f;
        (plus ? ring.towardPlus : ring.towardMinus) = *section;
    }
    implant.rings.push_back(
        {pose.center, pose.normal, along, -pose.normal, at.s, sigma, pose.lift, pose.boneUnder});
    return ring;
}

BarEnd portEnd(const TriMesh& shell, const Section& section, const PlacedRing& ring, float sigma)
{
    const glm::vec3 bottomMiddle = 0.5f * (shell.positions[section[0]] + shell.positions[section[1]]);
    return {bottomMiddle, ring.frame.n, ring.frame.t, sigma};
}

// The bridge from one ring's +s port to the next one's -s port, bent to the bone.
struct PlannedBridge {
    BarEnd start, end;
    Bar bar;
};

PlannedBridge planBridge(const PlateSpec& plate, const Surface* surface,
                         const std::vector<CentrelinePoint>& centreline, const TriMesh& shell,
                         const PlacedRing& from, const PlacedRing& to)
{
    const float reach = 0.5f * plate.ringOuterDiameter; // a port's distance from its ring's centre
    const BarEnd start = portEnd(shell, *from.towardPlus, from, from.frame.sigma + reach);
    const BarEnd end = portEnd(shell, *to.towardMinus, to, to.frame.sigma - reach);
    return {start, end, bendBar(surface, plate, centreline, start, end)};
}

// The bridge's sections into the shell, joined to the two rings' ports.
void addBridge(const PlateSpec& plate, const PlannedBridge& planned, const PlacedRing& from,
               const PlacedRing& to, Implant& implant)
{
    TriMesh& shell = implant.shell;
    ImplantBridge bridge{{planned.start}, planned.bar.raised};
    Section previous = *from.towardPlus;
    for (const BarFrame& frame : planned.bar.frames) {
        const Section section = addSection(shell, frame, 0.5f * plate.barWidth, plate.thickness);
        joinSections(shell, previous, section);
        for (const std::uint32_t bottom : {section[0], section[1]}) {
            implant.underside.push_back({bottom, -frame.n, frame.sigma});
        }
        previous = section;
        bridge.frames.push_back(frame);
    }
    joinSections(shell, previous, *to.towardMinus);
    bridge.frames.push_back(planned.end);
    implant.bridges.push_back(std::move(bridge));
}

Expected<Implant> build(const PlateSpec& plate, const RingSet& rings, const Baseline& baseline,
                        const Surface* surface)
{
    Implant implant;
    implant.centreline =
        baseline.centreline.empty() ? closePath(baseline, plate.system.minBendRadius) : baseline.centreline;
    const Expected<float> middle = checkBaseline(plate, baseline, implant.centreline);
    if (!middle) {
        return fail(middle.error());
    }
    if (Status fits = checkRingsFit(plate, rings); !fits) {
        return fail(fits.error());
    }
    const std::vector<float> offsets = plate.holeOffsets();
    // An end ring at each end, middle rings between.
    const auto elementAt = [&](std::size_t i) -> const RingElement& {
        return i == 0 || i + 1 == offsets.size() ? rings.end : rings.middle;
    };
    std::size_t ringVertices = 0, ringTriangles = 0;
    for (std::size_t i = 0; i < offsets.size(); ++i) {
        ringVertices += elementAt(i).mesh.positions.size();
        ringTriangles += elementAt(i).mesh.triangles.size();
    }
    implant.shell.positions.reserve(ringVertices);
    implant.shell.triangles.reserve(ringTriangles);
    std::vector<PlacedRing> placed;
    for (std::size_t i = 0; i < offsets.size(); ++i) {
        Expected<PlacedRing> ring = placeRing(plate, elementAt(i), surface, implant.centreline,
                                              *middle + offsets[i], i == 0, implant);
        if (!ring) {
            return fail(ring.error());
        }
        placed.push_back(*ring);
    }
    // The bridges are bent first, so that the shell grows once for all of them.
    std::vector<PlannedBridge> bridges;
    std::size_t frames = 0;
    for (std::size_t i = 0; i + 1 < placed.size(); ++i) {
        if (!placed[i].towardPlus || !placed[i + 1].towardMinus) {
            return fail("the ring elements have no ports facing each other along the plate");
        }
        bridges.push_back(
            planBridge(plate, surface, implant.centreline, implant.shell, placed[i], placed[i + 1]));
        frames += bridges.back().bar.frames.size();
    }
    // Four vertices a section; eight triangles between two.
    implant.shell.positions.reserve(ringVertices + 4 * frames);
    implant.shell.triangles.reserve(ringTriangles + 8 * (frames + bridges.size()));
    for (std::size_t i = 0; i < bridges.size(); ++i) {
        addBridge(plate, bridges[i], placed[i], placed[i + 1], implant);
    }
    implant.middle = centrelineAt(implant.centreline, *middle).p;
    computeVertexNormals(implant.shell);
    return implant;
}

} // namespace

Expected<Implant> buildImplant(const PlateSpec& plate, const RingSet& rings, const Baseline& baseline)
{
    return build(plate, rings, baseline, nullptr);
}

Expected<Implant> buildImplant(const PlateSpec& plate, const RingSet& rings, const Baseline& baseline,
                               const Surface& surface)
{
    return build(plate, rings, baseline, &surface);
}

} // namespace platefit
