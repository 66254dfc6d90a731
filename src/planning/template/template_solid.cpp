// Closing a template's top into a solid (see template_solid.h).
#include "planning/template/template_solid.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <string>
#include <unordered_map>
#include <unordered_set>
#include <vector>

#include "mesh/polygon_triangulation.h"
#include "mesh/unit_vector.h"
#include "planning/template/detail/mesh_edges.h"

namespace platefit {

namespace {

using Loop = std::vector<std::uint32_t>; // vertices in the order the top's boundary edges run

// The top's outlines: its edges in one triangle only, joined into loops in
// the direction the triangles run them.
Expected<std::vector<Loop>> outlines(const TriMesh& top)
{
    std::unordered_map<std::uint32_t, std::uint32_t> next;
    for (const auto& [from, to] : outlineEdges(top)) {
        if (!next.try_emplace(from, to).second) {
            return fail("the template's outline touches itself at a corner of the bone");
        }
    }
    std::vector<Loop> loops;
    std::unordered_set<std::uint32_t> visited;
    for (const auto& [start, ignored] : next) {
        if (visited.count(start) != 0) {
            continue;
        }
        Loop loop;
        for (std::uint32_t at = start; visited.insert(at).second;) {
            loop.push_back(at);
            const auto found = next.find(at);
            if (found == next.end()) {
                return fail("the template's outline is not closed");
            }
            at = found->second;
        }
        loops.push_back(std::move(loop));
    }
    return loops;
}

// The loop's area seen along up: positive when it runs counter-clockwise.
double areaAlong(const TriMesh& mesh, const Loop& loop, const glm::vec3& up)
{
    const glm::dvec3 origin(mesh.positions[loop.front()]);
    glm::dvec3 sum(0.0);
    for (std::size_t i = 0; i < loop.size(); ++i) {
        sum += glm::cross(glm::dvec3(mesh.positions[loop[i]]) - origin,
                          glm::dvec3(mesh.positions[loop[(i + 1) % loop.size()]]) - origin);
    }
    return 0.5 * glm::dot(sum, glm::dvec3(up));
}

// A hole of the top closed by triangles between its corners, split as its
// outline seen along up is (it runs clockwise seen from up, so the fill runs
// it the other way round).
void fillHole(TriMesh& mesh, const Loop& loop, const glm::vec3& up)
{
    std::vector<glm::vec3> flat = mesh.positions;
    for (std::uint32_t v : loop) {
        flat[v] -= glm::dot(flat[v], up) * up;
    }
    const Loop reversed(loop.rbegin(), loop.rend());
    triangulatePolygon(flat, reversed, mesh.triangles);
}

// The pilot hole whose rim the loop is (every corner on its wall), if any.
const PilotHole* rimOf(const TriMesh& mesh, const Loop& loop, std::span<const PilotHole> holes)
{
    for (const PilotHole& hole : holes) {
        if (std::all_of(loop.begin(), loop.end(),
                        [&](std::uint32_t v) { return hole.onWall(mesh.positions[v]); })) {
            return &hole;
        }
    }
    return nullptr;
}

// A wall straight down from a loop of the top to the base; its corners on
// the base in the loop's order. Outward as the top is: it runs the loop's
// edges the other way.
std::vector<std::uint32_t> addWall(TriMesh& mesh, const Loop& loop, const glm::vec3& up, float baseLevel)
{
    const std::size_t n = loop.size();
    std::vector<std::uint32_t> below(n);
    for (std::size_t i = 0; i < n; ++i) {
        const glm::vec3 p = mesh.positions[loop[i]];
        below[i] = std::uint32_t(mesh.positions.size());
        mesh.positions.push_back(p - (glm::dot(p, up) - baseLevel) * up);
    }
    for (std::size_t i = 0; i < n; ++i) {
        const std::size_t j = (i + 1) % n;
        mesh.triangles.push_back({loop[j], loop[i], below[i]});
        mesh.triangles.push_back({loop[j], below[i], below[j]});
    }
    return below;
}

// A pilot hole's rim turns on around its axis by at least this from one
// corner of the hole in the base to the next (radians: 0.015 mm at its
// radius). The rim's corners are where the top's finer triangles cross it,
// some of them a few thousandths of a mm apart, and the top moved off the
// rim's band wobbles by as much: carried down the axis one by one, they would
// double back on the base and leave its polygon crossing itself.
constexpr float kRimTurnRad = 0.02f;

float wrapAngle(float radians)
{
    return std::remainder(radians, 2.0f * std::numbers::pi_v<float>);
}

// A pilot hole's wall from its rim (a loop of the top) down its axis to the
// base: a corner of the rim that turns on around the axis by at least
// kRimTurnRad from the last one carried down is carried down too, the others
// share that one's corner on the base (their edge of the wall is one
// triangle). Returns the hole's corners on the base, in the loop's order.
std::vector<std::uint32_t> addHoleWall(TriMesh& mesh, const Loop& loop, const glm::vec3& up, float baseLevel,
                                       const PilotHole& hole)
{
    const glm::vec3 e1 = glm::normalize(
        glm::cross(hole.axis, std::abs(hole.axis.x) < 0.9f ? glm::vec3(1, 0, 0) : glm::vec3(0, 1, 0)));
    const glm::vec3 e2 = glm::cross(hole.axis, e1);
    const std::size_t n = loop.size();
    std::vector<float> turned(n, 0.0f); // from the first corner, round the axis
    float previous = 0.0f;
    for (std::size_t i = 0; i < n; ++i) {
        const glm::vec3 w = mesh.positions[loop[i]] - hole.point;
        const float angle = std::atan2(glm::dot(w, e2), glm::dot(w, e1));
        turned[i] = i == 0 ? 0.0f : turned[i - 1] + wrapAngle(angle - previous);
        previous = angle;
    }
    const float round = turned[n - 1] + wrapAngle(std::atan2(glm::dot(mesh.positions[loop[0]] - hole.point, e2),
                                                             glm::dot(mesh.positions[loop[0]] - hole.point, e1)) -
                                                  previous);
    const float sense = round < 0.0f ? -1.0f : 1.0f;
    std::vector<std::size_t> carried{0}; // the corners carried down, each the first of those sharing its corner
    for (std::size_t i = 1; i < n; ++i) {
        const bool turnsOn = sense * (turned[i] - turned[carried.back()]) >= kRimTurnRad;
        const bool beforeFirst = sense * (round - turned[i]) >= kRimTurnRad;
        if (turnsOn && beforeFirst) {
            carried.push_back(i);
        }
    }
    const float fall = -glm::dot(hole.axis, up);
    std::vector<std::uint32_t> onBase;
    std::vector<std::uint32_t> below(n);
    for (std::size_t k = 0, i = 0; i < n; ++i) {
        if (k < carried.size() && carried[k] == i) {
            const glm::vec3 p = mesh.positions[loop[i]];
            onBase.push_back(std::uint32_t(mesh.positions.size()));
            mesh.positions.push_back(p + ((glm::dot(p, up) - baseLevel) / fall) * hole.axis);
            ++k;
        }
        below[i] = onBase.back();
    }
    for (std::size_t i = 0; i < n; ++i) {
        const std::size_t j = (i + 1) % n;
        mesh.triangles.push_back({loop[j], loop[i], below[i]});
        if (below[j] != below[i]) {
            mesh.triangles.push_back({loop[j], below[i], below[j]});
        }
    }
    return onBase;
}

std::string degreesFromUp(const PilotHole& hole, const glm::vec3& up)
{
    return std::to_string(int(std::lround(glm::degrees(angleBetween(-hole.axis, up))))) + " degrees";
}

} // namespace

Expected<TemplateSolid> closeIntoSolid(const TriMesh& top, const glm::vec3& up, float baseDepthMm,
                                       std::span<const PilotHole> holes, const std::string& label,
                                       LabelLayout layout)
{
    if (top.triangles.empty()) {
        return fail("the template has no bone under it");
    }
    auto loops = outlines(top);
    if (!loops) {
        return Error{loops.error()};
    }
    std::vector<const PilotHole*> rims;
    for (const Loop& loop : *loops) {
        rims.push_back(rimOf(top, loop, holes));
    }
    for (const PilotHole& hole : holes) {
        if (std::count(rims.begin(), rims.end(), &hole) != 1) {
            return fail(hole.named() +
                        " does not pass through the template's top with bone all round it (it meets the "
                        "top's edge, another hole, or no bone near its ring)");
        }
    }
    TemplateSolid solid;
    solid.mesh.positions = top.positions;
    solid.mesh.triangles = top.triangles;
    solid.topTriangles = top.triangles.size();
    solid.up = up;
    float lowest = std::numeric_limits<float>::max();
    for (const glm::vec3& p : top.positions) {
        lowest = std::min(lowest, glm::dot(p, solid.up));
    }
    solid.baseLevel = lowest - baseDepthMm;

    std::size_t outer = loops->size();
    for (std::size_t l = 0; l < loops->size(); ++l) {
        if (rims[l] == nullptr && (outer == loops->size() || areaAlong(top, (*loops)[l], solid.up) >
                                                                 areaAlong(top, (*loops)[outer], solid.up))) {
            outer = l;
        }
    }
    if (outer == loops->size()) {
        return fail("the template's top has no outline (the bone there is closed)");
    }
    TriMesh& mesh = solid.mesh;
    for (std::size_t l = 0; l < loops->size(); ++l) {
        if (l != outer && rims[l] == nullptr) {
            fillHole(mesh, (*loops)[l], solid.up);
            ++solid.holesFilled;
        }
    }
    const std::size_t wallFirst = mesh.triangles.size();
    solid.wallsFirst = wallFirst;
    const std::vector<std::uint32_t> below =
        addWall(mesh, (*loops)[outer], solid.up, solid.baseLevel);
    if (!label.empty()) {
        solid.label = engraveLabel(mesh, (*loops)[outer], below, wallFirst, solid.up, solid.baseLevel, label,
                                   layout);
    }
    std::vector<std::vector<std::uint32_t>> holesInBase;
    for (std::size_t l = 0; l < loops->size(); ++l) {
        if (const PilotHole* hole = rims[l]) {
            if (angleBetween(-hole->axis, solid.up) > glm::radians(kPilotHoleSteepestDeg)) {
                return fail(hole->named() + " is " + degreesFromUp(*hole, solid.up) +
                            " from the base's normal, more than " +
                            std::to_string(int(kPilotHoleSteepestDeg)) +
                            ": too oblique to pass straight through the base");
            }
            const std::size_t first = mesh.triangles.size();
            const std::vector<std::uint32_t> rimBelow =
                addHoleWall(mesh, (*loops)[l], solid.up, solid.baseLevel, *hole);
            solid.pilotHoles.push_back({*hole, first, mesh.triangles.size()});
            holesInBase.emplace_back(rimBelow.rbegin(), rimBelow.rend());
        }
    }
    // The base faces down: its outline runs the other way round, and so do its holes.
    const std::vector<std::uint32_t> base(below.rbegin(), below.rend());
    const PolygonWithHolesSplit split =
        triangulatePolygonWithHoles(mesh.positions, base, holesInBase, mesh.triangles);
    if (split.holeOutside) {
        const PilotHole& hole = solid.pilotHoles[*split.holeOutside].hole;
        return fail(hole.named() +
                    " leaves the template through its side before it reaches the base (it is " +
                    degreesFromUp(hole, solid.up) +
                    " from the base's normal): a larger --margin or a smaller --base may keep it inside");
    }
    if (!split.earsOnly && !holesInBase.empty()) {
        return fail("its base, with its " + std::to_string(holesInBase.size()) +
                    " pilot holes, could not be split into triangles (no ear was left to cut): without "
                    "--holes it may be made");
    }
    if (!split.earsOnly) {
        return fail("the template's outline folds over itself seen from its base (" +
                    std::to_string(below.size()) + " corners): a smaller --margin may keep it simple");
    }
    return solid;
}

} // namespace platefit
