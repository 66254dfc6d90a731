// The invariants of a physical plate (plate_invariants.h), checked in the
// order of PlateInvariant. Each break is said with its place: the product's
// 1-based hole, ring and bar numbers, distances in mm and a point.
#include "planning/plate/plate_invariants.h"

#include <array>
#include <cmath>
#include <limits>
#include <vector>

#include "core/number_text.h"
#include "mesh/mesh_topology.h"
#include "mesh/rigid_copies.h"
#include "mesh/self_intersection.h"
#include "mesh/unit_vector.h"

namespace platefit {

namespace {

// Two triangles cross when each passes through the other's plane by more than
// this: float noise on a shell 100 mm from the origin is about 1e-5 mm.
constexpr float kCrossingTolerance = 1e-4f; // mm
// A ring is a copy of its element when no vertex is farther than this from the
// element moved rigidly: the float rounding of placing it 100 mm from the
// origin, far below the width of a triangle, which keeps any two of the
// element's triangles that share no corner apart.
constexpr float kCopyTolerance = 5e-5f; // mm
// A bar's tangent is taken from chords at least this long: over a chord of
// 0.1 mm the noise of float positions turns it by 1e-4 rad at most, however
// close to a port the bar has a frame.
constexpr float kBendChord = 0.1f; // mm
// What the bend check forgives, for the polyline a smooth bar is sampled as:
// a share of the allowed turn and an angle.
constexpr float kBendSlackShare = 0.05f;
constexpr float kBendSlackRadians = 0.5f * 3.14159265f / 180.0f; // 0.5 deg

// A limit: "6.0", "5.25", as many decimals as it has (two at most).
std::string limitText(float value)
{
    const std::string two = fixedText(value, 2);
    return two.back() == '0' ? fixedText(value, 1) : two;
}

// A measure: one decimal, more when that would read as its limit ("6.4 mm
// apart, 6.35 allowed" is fine; "6.4, at most 6.4" is not).
std::string measureText(float value, float limit)
{
    int decimals = 1;
    while (decimals < 3 && fixedText(value, decimals) == fixedText(limit, decimals)) {
        ++decimals;
    }
    return fixedText(value, decimals);
}

std::string pointText(const glm::vec3& p)
{
    return "(" + fixedText(p.x, 1) + ", " + fixedText(p.y, 1) + ", " + fixedText(p.z, 1) + ")";
}

// The 1-based number of the ring whose centre is nearest p (1 without rings).
int nearestRing(const Implant& implant, const glm::vec3& p)
{
    int nearest = 1;
    float best = std::numeric_limits<float>::max();
    for (std::size_t i = 0; i < implant.rings.size(); ++i) {
        const float d = glm::distance(implant.rings[i].centre, p);
        if (d < best) {
            best = d;
            nearest = int(i) + 1;
        }
    }
    return nearest;
}

std::string nearHole(const Implant& implant, const glm::vec3& p)
{
    return "near hole " + std::to_string(nearestRing(implant, p)) + " at " + pointText(p);
}

InvariantBreak broken(PlateInvariant invariant, std::string message)
{
    return {invariant, std::move(message)};
}

std::optional<InvariantBreak> checkClosed(const Implant& implant)
{
    const TriMesh& shell = implant.shell;
    const ShellCheck check = checkShell(shell);
    const auto edgeAt = [&] {
        return nearHole(implant,
                        0.5f * (shell.positions[check.badEdgeFrom] + shell.positions[check.badEdgeTo]));
    };
    const auto edges = [](std::size_t count) {
        return std::to_string(count) + (count == 1 ? " edge" : " edges");
    };
    const PlateInvariant closed = PlateInvariant::ClosedShell;
    if (shell.triangles.empty()) {
        return broken(closed, "the shell has no triangles");
    }
    if (check.boundaryEdges > 0) {
        return broken(closed, "the shell is open: " + edges(check.boundaryEdges) +
                                  " in one triangle only, the first " + edgeAt());
    }
    if (check.nonManifoldEdges > 0) {
        return broken(closed, "the shell is not a 2-manifold: " + edges(check.nonManifoldEdges) +
                                  " in three or more triangles, the first " + edgeAt());
    }
    if (check.misorientedEdges > 0) {
        return broken(closed, "the shell's triangles face different ways: " + edges(check.misorientedEdges) +
                                  " walked the same way by both their triangles, the first " + edgeAt());
    }
    if (check.components != 1) {
        const glm::uvec3& stray = shell.triangles[check.strayTriangle];
        const glm::vec3 centre =
            (shell.positions[stray.x] + shell.positions[stray.y] + shell.positions[stray.z]) / 3.0f;
        return broken(closed, "the shell is in " + std::to_string(check.components) +
                                  " pieces, not one: one of them " + nearHole(implant, centre));
    }
    if (!(check.volume > 0.0)) {
        return broken(closed, "the shell encloses " + fixedText(float(check.volume), 1) +
                                  " mm³: it is turned inside out");
    }
    return std::nullopt;
}

std::optional<InvariantBreak> checkCrossing(const Implant& implant,
                                            const std::vector<const TriMesh*>& elements)
{
    const std::vector<TriangleRun> rigid = elements.empty()
                                               ? std::vector<TriangleRun>{}
                                               : findRigidCopies(implant.shell, elements, kCopyTolerance);
    if (const auto crossing = findSelfCrossing(implant.shell, kCrossingTolerance, rigid)) {
        const int ring = nearestRing(implant, crossing->point);
        return broken(PlateInvariant::NoSelfIntersection, "triangles near hole " + std::to_string(ring) +
                                                              " intersect at " + pointText(crossing->point));
    }
    return std::nullopt;
}

std::string allowedText(float length)
{
    return limitText(length - kPitchShorterBy) + " to " + limitText(length + kPitchLongerBy) + " mm allowed";
}

// The layout's distance between the centres bar b joins.
float pitchOf(const PlateSpec& plate, std::size_t b)
{
    if (plate.straight()) {
        return plate.pitches[b];
    }
    const std::array<int, 2>& bar = plate.layout.bars[b];
    return glm::distance(plate.layout.vertex(bar[0]), plate.layout.vertex(bar[1]));
}

// "ring 2", or "node 1" for a junction without a hole.
std::string vertexText(const PlateSpec& plate, int vertex)
{
    return plate.layout.isNode(vertex) ? "node " + std::to_string(vertex - plate.holes() + 1)
                                       : "ring " + std::to_string(vertex + 1);
}

std::optional<InvariantBreak> checkPitch(const PlateSpec& plate, const Implant& implant)
{
    const std::size_t holes = std::size_t(plate.holes()), bars = plate.layout.bars.size();
    if (implant.rings.size() != holes || implant.nodes.size() != plate.layout.nodes.size() ||
        implant.bridges.size() != bars) {
        return broken(PlateInvariant::Pitch, "the plate has " + std::to_string(implant.rings.size()) +
                                                 " rings and " + std::to_string(implant.bridges.size()) +
                                                 " bars; " + plate.id + " has " + std::to_string(holes) +
                                                 " holes and " + std::to_string(bars) + " bars");
    }
    for (std::size_t b = 0; b < bars; ++b) {
        const ImplantBridge& bridge = implant.bridges[b];
        const float pitch = pitchOf(plate, b);
        const float apart =
            glm::distance(implant.vertex(bridge.from).centre, implant.vertex(bridge.to).centre);
        const float lo = pitch - kPitchShorterBy, hi = pitch + kPitchLongerBy;
        if (!(apart >= lo && apart <= hi)) {
            return broken(PlateInvariant::Pitch, "rings " + std::to_string(bridge.from + 1) + " and " +
                                                     std::to_string(bridge.to + 1) + " are " +
                                                     measureText(apart, apart < lo ? lo : hi) +
                                                     " mm apart: the pitch is " + limitText(pitch) + " mm (" +
                                                     allowedText(pitch) + ")");
        }
    }
    return std::nullopt;
}

std::optional<InvariantBreak> checkReach(const PlateSpec& plate, const Implant& implant)
{
    // A shaped plate's middle is one of its vertices: all of it lies within
    // its widest extent of it.
    const float reach = (plate.straight() ? 0.5f * plate.overallLength()
                                          : plate.overallLength() - 0.5f * plate.ringOuterDiameter) +
                        kReachBeyondHalfLength;
    const glm::vec3* farthest = nullptr;
    float most = 0.0f; // squared, then not
    for (const glm::vec3& p : implant.shell.positions) {
        const glm::vec3 off = p - implant.middle;
        const float d = glm::dot(off, off);
        if (!std::isfinite(d)) {
            return broken(PlateInvariant::Reach, "a vertex at " + pointText(p) + " is not a finite point");
        }
        if (d > most) {
            most = d;
            farthest = &p;
        }
    }
    most = std::sqrt(most);
    if (farthest && most > reach) {
        return broken(PlateInvariant::Reach,
                      "a vertex at " + pointText(*farthest) + " is " + measureText(most, reach) +
                          " mm from the plate's middle, at most " + limitText(reach) + " mm");
    }
    return std::nullopt;
}

// A bar's middle line as arc lengths from its first port, one per frame.
std::vector<float> arcLengths(const std::vector<BarFrame>& frames)
{
    std::vector<float> arcs(frames.size(), 0.0f);
    for (std::size_t k = 1; k < frames.size(); ++k) {
        arcs[k] = arcs[k - 1] + glm::distance(frames[k - 1].p, frames[k].p);
    }
    return arcs;
}

glm::vec3 pointAtArc(const std::vector<BarFrame>& frames, const std::vector<float>& arcs, float arc)
{
    for (std::size_t k = 1; k < frames.size(); ++k) {
        if (arcs[k] >= arc && arcs[k] > arcs[k - 1]) {
            const float f = (arc - arcs[k - 1]) / (arcs[k] - arcs[k - 1]);
            return frames[k - 1].p + f * (frames[k].p - frames[k - 1].p);
        }
    }
    return frames.back().p;
}

struct Tangent {
    float arc = 0.0f;
    glm::vec3 t{0.0f};
};

// The bar's tangents: its ports' (its rings' directions) at the ends, and
// between them the directions of chords of at least kBendChord, each at its
// middle (where a chord of a circle has the arc's tangent).
std::vector<Tangent> barTangents(const std::vector<BarFrame>& frames, const std::vector<float>& arcs)
{
    const float length = arcs.back();
    std::vector<Tangent> tangents{{0.0f, glm::normalize(frames.front().t)}};
    // Chords from knot to knot: a frame is a knot when the chord to it and the
    // bar after it are both long enough, so the last chord is too.
    std::size_t from = 0;
    for (std::size_t k = 1; k < frames.size(); ++k) {
        const bool end = k + 1 == frames.size();
        if (end || (arcs[k] - arcs[from] >= kBendChord && length - arcs[k] >= kBendChord)) {
            const glm::vec3 chord = frames[k].p - frames[from].p;
            const float chordLength = glm::length(chord);
            if (chordLength > 0.0f) {
                tangents.push_back({0.5f * (arcs[from] + arcs[k]), chord / chordLength});
            }
            from = k;
        }
    }
    tangents.push_back({length, glm::normalize(frames.back().t)});
    return tangents;
}

std::optional<InvariantBreak> checkBend(const PlateSpec& plate, const Implant& implant)
{
    const float radius = plate.system.minBendRadius;
    for (std::size_t b = 0; b < implant.bridges.size(); ++b) {
        const std::vector<BarFrame>& frames = implant.bridges[b].frames;
        if (frames.size() < 2 || !(radius > 0.0f)) {
            continue;
        }
        const std::vector<float> arcs = arcLengths(frames);
        const std::vector<Tangent> tangents = barTangents(frames, arcs);
        // The turn from one tangent to the next, summed: no pair turns more
        // than the sum between them, so most pairs need no angle of their own.
        std::vector<float> summed(tangents.size(), 0.0f);
        for (std::size_t k = 1; k < tangents.size(); ++k) {
            summed[k] = summed[k - 1] + angleBetween(tangents[k - 1].t, tangents[k].t);
        }
        float worstExcess = 0.0f, worstArc = 0.0f, worstTurn = 0.0f, worstAt = 0.0f;
        for (std::size_t i = 0; i < tangents.size(); ++i) {
            for (std::size_t j = i + 1; j < tangents.size(); ++j) {
                const float arc = tangents[j].arc - tangents[i].arc;
                const float allowed = (1.0f + kBendSlackShare) * arc / radius + kBendSlackRadians;
                if (summed[j] - summed[i] <= allowed) {
                    continue;
                }
                const float turn = angleBetween(tangents[i].t, tangents[j].t);
                if (!(turn - allowed <= worstExcess)) {
                    worstExcess = turn - allowed;
                    worstArc = arc;
                    worstTurn = turn;
                    worstAt = 0.5f * (tangents[i].arc + tangents[j].arc);
                }
            }
        }
        if (worstExcess > 0.0f) {
            const bool nearFirst = worstAt <= 0.5f * arcs.back();
            const int ring = nearFirst ? implant.bridges[b].from : implant.bridges[b].to;
            const float fromRing = nearFirst ? worstAt : arcs.back() - worstAt;
            return broken(PlateInvariant::BarBend,
                          "bar " + std::to_string(b + 1) + " bends to a " +
                              fixedText(worstArc / worstTurn, 1) + " mm radius " + fixedText(fromRing, 1) +
                              " mm from " + vertexText(plate, ring) + " (at least " + limitText(radius) +
                              " mm), at " + pointText(pointAtArc(frames, arcs, worstAt)));
        }
    }
    return std::nullopt;
}

std::optional<InvariantBreak> checkBarLength(const PlateSpec& plate, const Implant& implant)
{
    for (std::size_t b = 0; b < implant.bridges.size(); ++b) {
        const std::vector<BarFrame>& frames = implant.bridges[b].frames;
        const float length = frames.empty() ? 0.0f : arcLengths(frames).back();
        const float catalog = pitchOf(plate, b) - plate.ringOuterDiameter;
        const float lo = catalog - kPitchShorterBy, hi = catalog + kPitchLongerBy;
        if (!(length >= lo && length <= hi)) {
            return broken(PlateInvariant::BarLength, "bar " + std::to_string(b + 1) + " is " +
                                                         measureText(length, length < lo ? lo : hi) +
                                                         " mm long from port to port: it should be " +
                                                         limitText(catalog) + " mm (" + allowedText(catalog) +
                                                         ")");
        }
    }
    return std::nullopt;
}

} // namespace

const char* invariantName(PlateInvariant invariant)
{
    switch (invariant) {
    case PlateInvariant::ClosedShell: return "one closed shell";
    case PlateInvariant::NoSelfIntersection: return "no self-intersection";
    case PlateInvariant::Pitch: return "pitch";
    case PlateInvariant::Reach: return "reach";
    case PlateInvariant::BarBend: return "bar bend";
    case PlateInvariant::BarLength: return "bar length";
    }
    return "unknown";
}

std::optional<InvariantBreak> checkPlateInvariants(const PlateSpec& plate, const Implant& implant,
                                                   const RingSet* elements,
                                                   const std::vector<RingElement>* layoutElements)
{
    if (auto closed = checkClosed(implant)) {
        return closed;
    }
    std::vector<const TriMesh*> meshes;
    if (elements) {
        meshes = {&elements->end.mesh, &elements->middle.mesh, &elements->angle.mesh};
    }
    if (layoutElements) {
        for (const RingElement& element : *layoutElements) {
            meshes.push_back(&element.mesh);
        }
    }
    if (auto crossing = checkCrossing(implant, meshes)) {
        return crossing;
    }
    if (auto pitch = checkPitch(plate, implant)) {
        return pitch;
    }
    if (auto reach = checkReach(plate, implant)) {
        return reach;
    }
    if (auto bend = checkBend(plate, implant)) {
        return bend;
    }
    return checkBarLength(plate, implant);
}

} // namespace platefit
