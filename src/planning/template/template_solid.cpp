// Closing a template's top into a solid (see template_solid.h).
#include "planning/template/template_solid.h"

#include <algorithm>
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

} // namespace

glm::vec3 meanNormal(const TriMesh& mesh)
{
    glm::vec3 areaSum(0.0f);
    for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
        areaSum += triangleAreaNormal(mesh, t);
    }
    return unitOr(areaSum, glm::vec3(0.0f, 0.0f, 1.0f));
}

Expected<TemplateSolid> closeIntoSolid(const TriMesh& top, float baseDepthMm)
{
    if (top.triangles.empty()) {
        return fail("the template has no bone under it");
    }
    auto loops = outlines(top);
    if (!loops) {
        return Error{loops.error()};
    }
    if (loops->empty()) {
        return fail("the template's top has no outline (the bone there is closed)");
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

    const auto outer = std::max_element(loops->begin(), loops->end(), [&](const Loop& a, const Loop& b) {
        return areaAlong(top, a, solid.up) < areaAlong(top, b, solid.up);
    });
    for (auto loop = loops->begin(); loop != loops->end(); ++loop) {
        if (loop != outer) {
            fillHole(solid.mesh, *loop);
            ++solid.holesFilled;
        }
    }
    TriMesh& mesh = solid.mesh;
    const std::size_t n = outer->size();
    std::vector<std::uint32_t> below(n); // the outline's points dropped onto the base
    for (std::size_t i = 0; i < n; ++i) {
        const glm::vec3 p = mesh.positions[(*outer)[i]];
        below[i] = std::uint32_t(mesh.positions.size());
        mesh.positions.push_back(p - (glm::dot(p, solid.up) - solid.baseLevel) * solid.up);
    }
    for (std::size_t i = 0; i < n; ++i) {
        const std::size_t j = (i + 1) % n;
        mesh.triangles.push_back({(*outer)[j], (*outer)[i], below[i]});
        mesh.triangles.push_back({(*outer)[j], below[i], below[j]});
    }
    // The base faces down: its outline runs the other way round.
    const std::vector<std::uint32_t> base(below.rbegin(), below.rend());
    if (!triangulatePolygon(mesh.positions, base, mesh.triangles)) {
        return fail("the template's outline folds over itself seen from its base (" + std::to_string(n) +
                    " corners): a smaller --margin may keep it simple");
    }
    return solid;
}

} // namespace platefit
