// A pilot hole's wall, through or blind (see pilot_hole_wall.h).
#include "planning/template/pilot_hole_wall.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <tuple>

#include "core/number_text.h"
#include "mesh/unit_vector.h"

namespace platefit {

namespace {

// A pilot hole's rim turns on around its axis by at least this from one
// corner of the wall's far end to the next (radians: 0.015 mm at its
// radius). The rim's corners are where the top's finer triangles cross it,
// some of them a few thousandths of a mm apart, and the top moved off the
// rim's band wobbles by as much: carried down the axis one by one, they would
// double back on the base and leave its polygon crossing itself.
constexpr float kRimTurnRad = 0.02f;

// A blind hole's depth is tried from the deepest down in steps of this.
constexpr float kBlindDepthStepMm = 0.5f;

// The template's outline seen along up, flat.
struct FlatOutline {
    glm::vec3 e1{1.0f, 0.0f, 0.0f}, e2{0.0f, 1.0f, 0.0f};
    std::vector<glm::vec2> corners;

    glm::vec2 flat(const glm::vec3& p) const { return {glm::dot(p, e1), glm::dot(p, e2)}; }

    // Whether p, seen along up, lies inside the outline at least clearance from it.
    bool holdsBy(const glm::vec3& p, float clearance) const
    {
        const glm::vec2 q = flat(p);
        bool inside = false;
        for (std::size_t i = 0, j = corners.size() - 1; i < corners.size(); j = i++) {
            const glm::vec2 a = corners[j], b = corners[i];
            if ((a.y > q.y) != (b.y > q.y) && q.x < a.x + (q.y - a.y) / (b.y - a.y) * (b.x - a.x)) {
                inside = !inside;
            }
            const glm::vec2 ab = b - a;
            const float t = std::clamp(glm::dot(q - a, ab) / std::max(glm::dot(ab, ab), 1e-12f), 0.0f, 1.0f);
            if (glm::length(q - (a + t * ab)) < clearance) {
                return false;
            }
        }
        return inside;
    }
};

FlatOutline flatOutline(const HoleSurroundings& around)
{
    FlatOutline outline;
    std::tie(outline.e1, outline.e2) = squareTo(around.up);
    for (const glm::vec3& p : around.outline) {
        outline.corners.push_back(outline.flat(p));
    }
    return outline;
}

float along(const PilotHole& hole, const glm::vec3& p) { return glm::dot(p - hole.point, hole.axis); }

// Where the rim's corners land: carried down the axis to the base (through)
// or to a level along it (blind).
std::vector<glm::vec3> throughEnds(const std::vector<glm::vec3>& rim, const PilotHole& hole,
                                   const HoleSurroundings& around)
{
    const float fall = -glm::dot(hole.axis, around.up);
    std::vector<glm::vec3> ends;
    for (const glm::vec3& p : rim) {
        ends.push_back(p + ((glm::dot(p, around.up) - around.baseLevel) / fall) * hole.axis);
    }
    return ends;
}

std::vector<glm::vec3> blindEnds(const std::vector<glm::vec3>& rim, const PilotHole& hole, float bottom)
{
    std::vector<glm::vec3> ends;
    for (const glm::vec3& p : rim) {
        ends.push_back(p + (bottom - along(hole, p)) * hole.axis);
    }
    return ends;
}

// Whether every end lies inside the outline, seen along up, by the clearance.
bool insideOutline(const std::vector<glm::vec3>& ends, const FlatOutline& outline)
{
    return std::all_of(ends.begin(), ends.end(),
                       [&](const glm::vec3& p) { return outline.holdsBy(p, kPilotHoleClearanceMm); });
}

// Where the hole, through, would meet the base.
HoleInBase inBase(const PilotHole& hole, const HoleSurroundings& around)
{
    const float fall = -glm::dot(hole.axis, around.up);
    return {hole.point + ((glm::dot(hole.point, around.up) - around.baseLevel) / fall) * hole.axis,
            0.5f * kPilotHoleDiameterMm / fall};
}

// Whether the hole in the base stays kPilotHoleClearanceMm off every one through so far.
bool clearOfHoles(const HoleInBase& hole, const HoleSurroundings& around)
{
    return std::all_of(around.through.begin(), around.through.end(), [&](const HoleInBase& other) {
        return glm::length(hole.centre - other.centre) >= hole.reach + other.reach + kPilotHoleClearanceMm;
    });
}

// Whether every end lies above the base by the clearance.
bool aboveBase(const std::vector<glm::vec3>& ends, const HoleSurroundings& around)
{
    return std::all_of(ends.begin(), ends.end(), [&](const glm::vec3& p) {
        return glm::dot(p, around.up) >= around.baseLevel + kPilotHoleClearanceMm;
    });
}

// The rim's corners that are carried down the axis (each the first of those
// sharing its corner at the wall's far end): a corner that turns on around
// the axis by at least kRimTurnRad from the last one carried down is carried
// too.
std::vector<std::size_t> carriedCorners(const std::vector<glm::vec3>& rim, const PilotHole& hole)
{
    const std::vector<float> turned = turnsRound(hole, rim);
    const std::size_t n = rim.size();
    const float round = turned[n];
    const float sense = round < 0.0f ? -1.0f : 1.0f;
    std::vector<std::size_t> carried{0};
    for (std::size_t i = 1; i < n; ++i) {
        const bool turnsOn = sense * (turned[i] - turned[carried.back()]) >= kRimTurnRad;
        const bool beforeFirst = sense * (round - turned[i]) >= kRimTurnRad;
        if (turnsOn && beforeFirst) {
            carried.push_back(i);
        }
    }
    return carried;
}

// The wall from the rim to the ends of its carried corners (the others share
// the last carried one's end: their edge of the wall is one triangle).
// Outward as the top is: it runs the rim's edges the other way. Returns the
// ends' vertices, in the rim's order.
std::vector<std::uint32_t> addWall(TriMesh& mesh, std::span<const std::uint32_t> rim,
                                   const std::vector<std::size_t>& carried, const std::vector<glm::vec3>& ends)
{
    const std::size_t n = rim.size();
    std::vector<std::uint32_t> farEnd;
    std::vector<std::uint32_t> below(n);
    for (std::size_t k = 0, i = 0; i < n; ++i) {
        if (k < carried.size() && carried[k] == i) {
            farEnd.push_back(std::uint32_t(mesh.positions.size()));
            mesh.positions.push_back(ends[i]);
            ++k;
        }
        below[i] = farEnd.back();
    }
    for (std::size_t i = 0; i < n; ++i) {
        const std::size_t j = (i + 1) % n;
        mesh.triangles.push_back({rim[j], rim[i], below[i]});
        if (below[j] != below[i]) {
            mesh.triangles.push_back({rim[j], below[i], below[j]});
        }
    }
    return farEnd;
}

std::string wholeDegrees(float degrees) { return std::to_string(int(std::lround(degrees))) + " degrees"; }

} // namespace

std::string PilotHoleWall::described() const
{
    const std::string name = "plate " + std::to_string(hole.plate) + "'s hole " + std::to_string(hole.hole);
    if (blind == BlindReason::None) {
        return name + ": through";
    }
    const std::string start = name + ": blind, " + fixedText(blindDepthMm, 1) + " mm deep: ";
    switch (blind) {
    case BlindReason::Steep:
        return start + "its axis is " + wholeDegrees(degreesFromUp) + " from the base's normal, more than " +
               wholeDegrees(kPilotHoleSteepestDeg);
    case BlindReason::LeavesSide:
        return start + "its axis leaves through the template's side before the base (" +
               wholeDegrees(degreesFromUp) + " from the base's normal)";
    case BlindReason::MeetsHole:
        return start + "through, it would meet another hole before the base";
    case BlindReason::CrossesTemplate:
    case BlindReason::None:
        break;
    }
    return start + "deeper, it would run into another part of the template";
}

Expected<PilotHoleWall> addPilotHoleWall(TriMesh& mesh, std::span<const std::uint32_t> rim,
                                         const PilotHole& hole, HoleSurroundings& around,
                                         std::vector<std::uint32_t>& onBase)
{
    std::vector<glm::vec3> corners;
    for (std::uint32_t v : rim) {
        corners.push_back(mesh.positions[v]);
    }
    const FlatOutline outline = flatOutline(around);
    PilotHoleWall wall{hole, mesh.triangles.size()};
    wall.degreesFromUp = glm::degrees(angleBetween(-hole.axis, around.up));
    const std::vector<std::size_t> carried = carriedCorners(corners, hole);
    if (wall.degreesFromUp > kPilotHoleSteepestDeg) {
        wall.blind = BlindReason::Steep;
    } else if (!insideOutline(throughEnds(corners, hole, around), outline)) {
        wall.blind = BlindReason::LeavesSide;
    } else if (!clearOfHoles(inBase(hole, around), around)) {
        wall.blind = BlindReason::MeetsHole;
    } else if (hole.deepestMm < std::numeric_limits<float>::infinity()) {
        wall.blind = BlindReason::CrossesTemplate;
    } else {
        around.through.push_back(inBase(hole, around));
        onBase = addWall(mesh, rim, carried, throughEnds(corners, hole, around));
        wall.end = mesh.triangles.size();
        return wall;
    }
    float deepestRim = -std::numeric_limits<float>::infinity();
    for (const glm::vec3& p : corners) {
        deepestRim = std::max(deepestRim, along(hole, p));
    }
    for (float depth = std::min(hole.deepestMm, kBlindPilotHoleDeepestMm);
         depth >= kBlindPilotHoleShallowestMm - 1e-4f; depth -= kBlindDepthStepMm) {
        const std::vector<glm::vec3> ends = blindEnds(corners, hole, deepestRim + depth);
        if (!insideOutline(ends, outline) || !aboveBase(ends, around)) {
            continue;
        }
        const std::vector<std::uint32_t> bottom = addWall(mesh, rim, carried, ends);
        // The bottom, square to the axis, a fan about its centre on the axis;
        // it faces back up the hole, so it runs the wall's far edges the other way.
        const auto centre = std::uint32_t(mesh.positions.size());
        mesh.positions.push_back(hole.point + (deepestRim + depth) * hole.axis);
        for (std::size_t k = 0; k < bottom.size(); ++k) {
            mesh.triangles.push_back({centre, bottom[(k + 1) % bottom.size()], bottom[k]});
        }
        wall.blindDepthMm = depth;
        wall.end = mesh.triangles.size();
        return wall;
    }
    return fail(hole.named() + " has no room along its axis even for a blind hole " +
                fixedText(kBlindPilotHoleShallowestMm, 1) + " mm deep (it is " + wholeDegrees(wall.degreesFromUp) +
                " from the base's normal): a larger --margin or --base may give it room");
}

} // namespace platefit
