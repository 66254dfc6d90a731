// Closing a template's top into a solid (see template_solid.h).
#include "planning/template/template_solid.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <unordered_map>
#include <unordered_set>
#include <vector>

#include "mesh/polygon_triangulation.h"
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

// Why the hole's rim is not one outline of the top of its own: the top
// crosses its axis twice near its ring, its rim runs into the top's edge, a
// hole in the bone or another pilot hole, or the top does not reach it.
std::string rimMissing(const TriMesh& top, const std::vector<Loop>& loops, std::size_t outer,
                       const std::vector<const PilotHole*>& rims, const PilotHole& hole,
                       std::span<const PilotHole> holes)
{
    if (std::count(rims.begin(), rims.end(), &hole) > 1) {
        return "the top crosses its axis more than once within " + std::to_string(int(hole.reachMm)) +
               " mm of its ring";
    }
    for (std::size_t l = 0; l < loops.size(); ++l) {
        const Loop& loop = loops[l];
        if (std::none_of(loop.begin(), loop.end(),
                         [&](std::uint32_t v) { return hole.onWall(top.positions[v]); })) {
            continue;
        }
        for (const PilotHole& other : holes) {
            if (&other != &hole && std::any_of(loop.begin(), loop.end(), [&](std::uint32_t v) {
                    return other.onWall(top.positions[v]);
                })) {
                return "it runs into " + other.named();
            }
        }
        return l == outer ? "its rim runs into the top's outer edge"
                          : "its rim runs into a hole in the bone, closed over in the template";
    }
    return "the top does not reach its axis near its ring";
}

} // namespace

std::size_t fillBoneHoles(TriMesh& top, const glm::vec3& up)
{
    const auto loops = outlines(top);
    if (!loops || loops->empty()) {
        return 0;
    }
    std::size_t outer = 0;
    for (std::size_t l = 1; l < loops->size(); ++l) {
        if (areaAlong(top, (*loops)[l], up) > areaAlong(top, (*loops)[outer], up)) {
            outer = l;
        }
    }
    for (std::size_t l = 0; l < loops->size(); ++l) {
        if (l != outer) {
            fillHole(top, (*loops)[l], up);
        }
    }
    return loops->size() - 1;
}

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
    for (const PilotHole& hole : holes) {
        if (std::count(rims.begin(), rims.end(), &hole) != 1) {
            return fail(hole.named() + " does not pass through the template's top with bone all round it (" +
                        rimMissing(top, *loops, outer, rims, hole, holes) + ")");
        }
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
    HoleSurroundings around{solid.up, solid.baseLevel, {}, {}};
    for (std::uint32_t v : (*loops)[outer]) {
        around.outline.push_back(top.positions[v]);
    }
    std::vector<std::vector<std::uint32_t>> holesInBase;
    std::vector<std::size_t> throughWalls; // each hole in the base's wall in solid.pilotHoles
    for (std::size_t l = 0; l < loops->size(); ++l) {
        if (const PilotHole* hole = rims[l]) {
            std::vector<std::uint32_t> onBase;
            auto wall = addPilotHoleWall(mesh, (*loops)[l], *hole, around, onBase);
            if (!wall) {
                return Error{wall.error()};
            }
            if (wall->blind == BlindReason::None) {
                throughWalls.push_back(solid.pilotHoles.size());
                holesInBase.emplace_back(onBase.rbegin(), onBase.rend());
            }
            solid.pilotHoles.push_back(std::move(*wall));
        }
    }
    // The base faces down: its outline runs the other way round, and so do its holes.
    const std::vector<std::uint32_t> base(below.rbegin(), below.rend());
    const PolygonWithHolesSplit split =
        triangulatePolygonWithHoles(mesh.positions, base, holesInBase, mesh.triangles);
    if (split.holeOutside) {
        const PilotHoleWall& wall = solid.pilotHoles[throughWalls[*split.holeOutside]];
        return fail(wall.hole.named() + " meets the base outside its outline (a defect, please report it: it is " +
                    std::to_string(int(std::lround(wall.degreesFromUp))) + " degrees from the base's normal)");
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
