// The cut along fracture lines (see bone_cut.h): the ribbon swept from the
// line, the mesh's edges that pass through it, and the triangles split there.
#include "planning/fragments/bone_cut.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>
#include <unordered_set>

#include "core/stopwatch.h"
#include "mesh/ray_triangle.h"
#include "planning/fragments/detail/edge_cuts.h"
#include "planning/fragments/detail/plane_cut.h"

namespace platefit {

namespace {

// How deep the bone is under a point of its surface: to where a ray along
// -normal leaves it, and a little more.
float depthUnder(const Surface& surface, const glm::vec3& point, const glm::vec3& normal)
{
    constexpr float kOffSurfaceMm = 0.05f;
    const Ray inward{point - kOffSurfaceMm * normal, -normal, 0.0f, kCutFarSideMm};
    const std::optional<SurfaceHit> far = surface.pick(inward);
    return far ? far->distance + kOffSurfaceMm + kCutOverhangMm : kCutMaxDepthMm;
}

// The line in even stretches of at most kCutStretchMm, each point's normal
// the mean of the line's normals within half a stretch of it: a line traced
// on the bone comes in small, uneven steps, and a surface swept from steps as
// short as those would twist with every facet the trace crossed.
CutLine evenStretches(const CutLine& line)
{
    std::vector<float> s(line.points.size(), 0.0f);
    for (std::size_t i = 1; i < s.size(); ++i) {
        s[i] = s[i - 1] + glm::length(line.points[i] - line.points[i - 1]);
    }
    const float total = s.back();
    const int stretches = std::max(1, int(std::ceil(total / kCutStretchMm)));
    const float step = total / float(stretches);
    CutLine even;
    std::size_t segment = 0;
    for (int k = 0; k <= stretches; ++k) {
        const float at = k == stretches ? total : float(k) * step;
        while (segment + 2 < s.size() && s[segment + 1] < at) {
            ++segment;
        }
        const float span = s[segment + 1] - s[segment];
        const float share = span > 0.0f ? std::clamp((at - s[segment]) / span, 0.0f, 1.0f) : 0.0f;
        even.points.push_back(glm::mix(line.points[segment], line.points[segment + 1], share));
        glm::vec3 normal(0.0f);
        for (std::size_t i = 0; i < s.size(); ++i) {
            if (std::abs(s[i] - at) <= 0.5f * step) {
                normal += line.normals[i];
            }
        }
        const std::size_t nearest = share < 0.5f ? segment : segment + 1;
        even.normals.push_back(glm::length(normal) > 1e-6f ? glm::normalize(normal) : line.normals[nearest]);
    }
    return even;
}

struct RibbonTriangle {
    glm::vec3 a, b, c;
    Box box = Box::none();
};

// The line in even stretches (evenStretches), or why it cannot be cut along.
Expected<CutLine> evenLineOf(const CutLine& drawn, std::size_t index)
{
    const std::string where = "cut line " + std::to_string(index + 1) + ": ";
    if (drawn.normals.size() != drawn.points.size()) {
        return fail(where + "has " + std::to_string(drawn.points.size()) + " points but " +
                    std::to_string(drawn.normals.size()) + " normals");
    }
    constexpr float kShortestLineMm = 1e-3f;
    float length = 0.0f;
    for (std::size_t i = 1; i < drawn.points.size(); ++i) {
        length += glm::length(drawn.points[i] - drawn.points[i - 1]);
    }
    if (drawn.points.size() < 2 || length < kShortestLineMm) {
        return fail(where + "needs two points apart");
    }
    return evenStretches(drawn);
}

// The surface the line sweeps: from each point of the line, a segment from
// the overhang above the bone to its depth below along -normal; consecutive
// segments joined by two triangles, so the ribbon has no gap where the line
// bends or its normals turn. It runs on past both ends of the line by the
// overhang, along the line's direction there.
std::vector<RibbonTriangle> ribbonOf(CutLine line, std::vector<float> depths)
{
    // Past each end, as deep as the end (the point run on to is off the bone).
    const auto runOn = [&](std::size_t end, std::size_t inner) {
        return line.points[end] + kCutOverhangMm * glm::normalize(line.points[end] - line.points[inner]);
    };
    const std::size_t last = line.points.size() - 1;
    const glm::vec3 before = runOn(0, 1), after = runOn(last, last - 1);
    line.points.insert(line.points.begin(), before);
    line.normals.insert(line.normals.begin(), line.normals.front());
    depths.insert(depths.begin(), depths.front());
    line.points.push_back(after);
    line.normals.push_back(line.normals.back());
    depths.push_back(depths.back());
    std::vector<glm::vec3> tops, bottoms;
    for (std::size_t i = 0; i < line.points.size(); ++i) {
        tops.push_back(line.points[i] + kCutOverhangMm * line.normals[i]);
        bottoms.push_back(line.points[i] - depths[i] * line.normals[i]);
    }
    std::vector<RibbonTriangle> ribbon;
    const auto add = [&](const glm::vec3& a, const glm::vec3& b, const glm::vec3& c) {
        RibbonTriangle triangle{a, b, c};
        for (const glm::vec3& corner : {a, b, c}) {
            triangle.box.include(corner);
        }
        ribbon.push_back(triangle);
    };
    for (std::size_t i = 0; i + 1 < line.points.size(); ++i) {
        add(tops[i], tops[i + 1], bottoms[i + 1]);
        add(tops[i], bottoms[i + 1], bottoms[i]);
    }
    return ribbon;
}

// Triangles of the mesh near enough to the ribbon to be crossed by it.
std::vector<std::uint32_t> trianglesNearRibbon(const Surface& surface, const std::vector<RibbonTriangle>& ribbon)
{
    std::unordered_set<std::uint32_t> near;
    std::vector<std::uint32_t> found;
    for (const RibbonTriangle& triangle : ribbon) {
        found.clear();
        surface.trianglesNear(triangle.box.centre(), 0.5f * triangle.box.diagonal() + 0.01f, found);
        near.insert(found.begin(), found.end());
    }
    std::vector<std::uint32_t> sorted(near.begin(), near.end());
    std::sort(sorted.begin(), sorted.end());
    return sorted;
}

// Where the segment from p to q passes through the triangle, as a share of the way from p.
std::optional<float> segmentThrough(const glm::vec3& p, const glm::vec3& q, const RibbonTriangle& triangle)
{
    const auto hit = rayThroughTriangle(p, q - p, triangle.a, triangle.b, triangle.c);
    if (!hit || hit->t <= 0.0f || hit->t >= 1.0f) {
        return std::nullopt;
    }
    return hit->t;
}

// An edge is cut where it passes through the ribbon an odd number of times
// (an edge that goes through and back again has its ends on one side): at the
// middle of its crossings. A triangle the ribbon passes through whole then has
// two of its edges cut, or none.
void findEdgeCuts(const TriMesh& mesh, const std::vector<std::uint32_t>& triangles,
                  const std::vector<RibbonTriangle>& ribbon, EdgeCuts& cuts)
{
    std::unordered_set<std::uint64_t> seen;
    std::vector<float> crossings;
    for (const std::uint32_t t : triangles) {
        for (int k = 0; k < 3; ++k) {
            const std::uint32_t a = mesh.triangles[t][k], b = mesh.triangles[t][(k + 1) % 3];
            if (!seen.insert(edgeKey(a, b)).second) {
                continue; // an edge of two triangles, looked at already
            }
            const glm::vec3 low = mesh.positions[std::min(a, b)], high = mesh.positions[std::max(a, b)];
            Box edgeBox = Box::none();
            edgeBox.include(low);
            edgeBox.include(high);
            crossings.clear();
            for (const RibbonTriangle& triangle : ribbon) {
                const bool apart = glm::any(glm::lessThan(edgeBox.max, triangle.box.min)) ||
                                   glm::any(glm::greaterThan(edgeBox.min, triangle.box.max));
                if (!apart) {
                    if (const auto share = segmentThrough(low, high, triangle)) {
                        crossings.push_back(*share);
                    }
                }
            }
            // Through an edge the ribbon's triangles share, both say so: once.
            std::sort(crossings.begin(), crossings.end());
            constexpr float kSameCrossing = 1e-5f;
            crossings.erase(std::unique(crossings.begin(), crossings.end(),
                                        [](float x, float y) { return y - x < kSameCrossing; }),
                            crossings.end());
            if (crossings.size() % 2 == 1) {
                cuts.emplace(edgeKey(a, b), EdgeCut{crossings[crossings.size() / 2]});
            }
        }
    }
}

} // namespace

Expected<TriMesh> cutAlongLines(const Surface& surface, std::span<const CutLine> lines)
{
    TriMesh mesh = surface.mesh();
    for (std::size_t i = 0; i < lines.size(); ++i) {
        // Each line cuts the mesh as the lines before it left it: a later one
        // may cross an earlier cut. The bone's depth is the same either way.
        auto line = evenLineOf(lines[i], i);
        if (!line) {
            return fail(line.error());
        }
        std::vector<float> depths;
        for (std::size_t k = 0; k < line->points.size(); ++k) {
            depths.push_back(depthUnder(surface, line->points[k], line->normals[k]));
        }
        EdgeCuts cuts;
        if (const std::optional<CutPlane> plane = planeOfLine(*line)) {
            cuts = planeCuts(mesh, *plane, *line, *std::max_element(depths.begin(), depths.end()));
        }
        if (cuts.empty()) {
            std::shared_ptr<const Surface> cutSoFar; // the mesh as the lines before this one cut it
            if (i > 0) {
                auto built = Surface::build(std::make_shared<const TriMesh>(mesh));
                if (!built) {
                    return fail(built.error());
                }
                cutSoFar = *built;
            }
            const std::vector<RibbonTriangle> ribbon = ribbonOf(*line, depths);
            findEdgeCuts(mesh, trianglesNearRibbon(cutSoFar ? *cutSoFar : surface, ribbon), ribbon, cuts);
        }
        keepSplittableCuts(mesh, cuts);
        keepLoopsAlongLine(mesh, cuts, *line);
        splitAlongCuts(mesh, cuts);
    }
    return mesh;
}

Expected<Bone> cutBone(const Bone& bone, std::span<const CutLine> lines)
{
    if (lines.empty()) {
        return bone;
    }
    auto mesh = cutAlongLines(*bone.surface, lines);
    if (!mesh) {
        return fail(mesh.error());
    }
    const Stopwatch clock;
    auto surface = Surface::build(std::make_shared<const TriMesh>(std::move(*mesh)));
    if (!surface) {
        return fail(surface.error());
    }
    Bone cut = bone;
    cut.surface = *surface;
    cut.bvhMs = clock.elapsedMs();
    return cut;
}

} // namespace platefit
