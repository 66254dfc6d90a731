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

// A hole of the top closed by a fan of triangles from its centre.
void fillHole(TriMesh& mesh, const Loop& loop)
{
    glm::vec3 centre(0.0f);
    for (std::uint32_t v : loop) {
        centre += mesh.positions[v];
    }
    const auto middle = std::uint32_t(mesh.positions.size());
    mesh.positions.push_back(centre / float(loop.size()));
    for (std::size_t i = 0; i < loop.size(); ++i) {
        mesh.triangles.push_back({loop[(i + 1) % loop.size()], loop[i], middle});
    }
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

// A wall from a loop of the top down to the base, each corner carried along
// `down` (unit, dot(down, up) < 0) to the base plane; its corners on the base
// in the loop's order. Outward as the top is: it runs the loop's edges the
// other way.
std::vector<std::uint32_t> addWall(TriMesh& mesh, const Loop& loop, const glm::vec3& up, float baseLevel,
                                   const glm::vec3& down)
{
    const float fall = -glm::dot(down, up); // how far down per mm along down
    const std::size_t n = loop.size();
    std::vector<std::uint32_t> below(n);
    for (std::size_t i = 0; i < n; ++i) {
        const glm::vec3 p = mesh.positions[loop[i]];
        below[i] = std::uint32_t(mesh.positions.size());
        mesh.positions.push_back(p + ((glm::dot(p, up) - baseLevel) / fall) * down);
    }
    for (std::size_t i = 0; i < n; ++i) {
        const std::size_t j = (i + 1) % n;
        mesh.triangles.push_back({loop[j], loop[i], below[i]});
        mesh.triangles.push_back({loop[j], below[i], below[j]});
    }
    return below;
}

std::string degreesFromUp(const PilotHole& hole, const glm::vec3& up)
{
    return std::to_string(int(std::lround(glm::degrees(angleBetween(-hole.axis, up))))) + " degrees";
}

} // namespace

glm::vec3 meanNormal(const TriMesh& mesh)
{
    glm::vec3 areaSum(0.0f);
    for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
        areaSum += triangleAreaNormal(mesh, t);
    }
    return unitOr(areaSum, glm::vec3(0.0f, 0.0f, 1.0f));
}

Expected<TemplateSolid> closeIntoSolid(const TriMesh& top, float baseDepthMm,
                                       std::span<const PilotHole> holes, const std::string& label)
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
    solid.up = meanNormal(top);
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
            fillHole(mesh, (*loops)[l]);
            ++solid.holesFilled;
        }
    }
    const std::size_t wallFirst = mesh.triangles.size();
    const std::vector<std::uint32_t> below =
        addWall(mesh, (*loops)[outer], solid.up, solid.baseLevel, -solid.up);
    if (!label.empty()) {
        solid.label = engraveLabel(mesh, (*loops)[outer], below, wallFirst, solid.up, solid.baseLevel, label);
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
                addWall(mesh, (*loops)[l], solid.up, solid.baseLevel, hole->axis);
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
