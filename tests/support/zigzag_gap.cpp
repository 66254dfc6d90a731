// A zigzag fracture gap (see zigzag_gap.h): the band's shape, a red-green
// refinement near it, and the triangles that meet it removed.
#include "support/zigzag_gap.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <map>

namespace platefit::test {

namespace {

// A triangle wave of period 1: 0 at 0, 1 at 1/4, -1 at 3/4; its corners at k/2 - 1/4.
float triangleWave(float x)
{
    const float y = x + 0.25f;
    return 1.0f - 4.0f * std::abs(y - std::floor(y) - 0.5f);
}

// The corners of a triangle wave of `period` starting at `phase` within [from, to].
void addCorners(std::vector<float>& vs, float period, float phase, float from, float to)
{
    const float half = 0.5f * period;
    for (float v = phase - 0.25f * period + half * std::floor((from - phase) / half); v <= to; v += half) {
        if (v > from) {
            vs.push_back(v);
        }
    }
}

// The v at which the band's edges turn, with from and to, in order.
std::vector<float> breaks(const ZigzagBand& band, float from, float to)
{
    std::vector<float> vs{from, to};
    addCorners(vs, band.period, 0.0f, from, to);
    addCorners(vs, band.widthPeriod, band.widthPhase, from, to);
    std::sort(vs.begin(), vs.end());
    vs.erase(std::remove_if(vs.begin(), vs.end(), [&](float v) { return v > to; }), vs.end());
    vs.erase(std::unique(vs.begin(), vs.end()), vs.end());
    return vs;
}

using Polygon = std::vector<glm::vec2>;

// Whether two convex polygons (or segments) share a point: no edge's normal separates them.
bool overlap(const Polygon& a, const Polygon& b)
{
    const auto separates = [&](const Polygon& from) {
        for (std::size_t i = 0; i < from.size(); ++i) {
            const glm::vec2 edge = from[(i + 1) % from.size()] - from[i];
            const glm::vec2 axis{-edge.y, edge.x};
            constexpr float far = std::numeric_limits<float>::infinity();
            float loA = far, hiA = -far, loB = far, hiB = -far;
            for (const glm::vec2& p : a) {
                loA = std::min(loA, glm::dot(p, axis));
                hiA = std::max(hiA, glm::dot(p, axis));
            }
            for (const glm::vec2& p : b) {
                loB = std::min(loB, glm::dot(p, axis));
                hiB = std::max(hiB, glm::dot(p, axis));
            }
            if (hiA < loB || hiB < loA) {
                return true;
            }
        }
        return false;
    };
    return !separates(a) && !separates(b);
}

std::uint64_t edgeKey(std::uint32_t a, std::uint32_t b)
{
    return (std::uint64_t(std::min(a, b)) << 32) | std::max(a, b);
}

float longestEdge(const TriMesh& mesh, const glm::uvec3& t)
{
    const glm::vec3 &a = mesh.positions[t.x], &b = mesh.positions[t.y], &c = mesh.positions[t.z];
    return std::max({glm::distance(a, b), glm::distance(b, c), glm::distance(c, a)});
}

// One round of red-green refinement: triangles near `centre` with an edge over
// `finest` split into four at their edges' midpoints, a neighbour with one of
// its edges split halved across it, one with two of them split into four too
// (so every split edge is split on both sides: no T-junction). False when
// nothing was split.
bool refineOnce(TriMesh& mesh, const glm::vec3& centre, float radius, float finest)
{
    std::map<std::uint64_t, std::uint32_t>
        split; // edge -> its midpoint (a std::map: the same mesh every run)
    const auto near = [&](const glm::uvec3& t) {
        return std::min({glm::distance(mesh.positions[t.x], centre),
                         glm::distance(mesh.positions[t.y], centre),
                         glm::distance(mesh.positions[t.z], centre)}) <= radius;
    };
    for (const glm::uvec3& t : mesh.triangles) {
        if (near(t) && longestEdge(mesh, t) > finest) {
            split.emplace(edgeKey(t.x, t.y), 0);
            split.emplace(edgeKey(t.y, t.z), 0);
            split.emplace(edgeKey(t.z, t.x), 0);
        }
    }
    if (split.empty()) {
        return false;
    }
    const auto marked = [&](std::uint32_t a, std::uint32_t b) { return split.count(edgeKey(a, b)) > 0; };
    for (bool grew = true; grew;) {
        grew = false;
        for (const glm::uvec3& t : mesh.triangles) {
            const int count = int(marked(t.x, t.y)) + int(marked(t.y, t.z)) + int(marked(t.z, t.x));
            if (count == 2) {
                split.emplace(edgeKey(t.x, t.y), 0);
                split.emplace(edgeKey(t.y, t.z), 0);
                split.emplace(edgeKey(t.z, t.x), 0);
                grew = true;
            }
        }
    }
    for (auto& [key, middle] : split) {
        middle = std::uint32_t(mesh.positions.size());
        mesh.positions.push_back(0.5f * (mesh.positions[std::uint32_t(key >> 32)] +
                                         mesh.positions[std::uint32_t(key & 0xffffffffu)]));
    }
    std::vector<glm::uvec3> out;
    out.reserve(mesh.triangles.size() * 2);
    for (const glm::uvec3& t : mesh.triangles) {
        const std::array<std::uint32_t, 3> v{t.x, t.y, t.z};
        std::array<int, 3> m{-1, -1, -1}; // midpoint of edge v[i] v[i + 1]
        int count = 0;
        for (int i = 0; i < 3; ++i) {
            const auto found = split.find(edgeKey(v[i], v[(i + 1) % 3]));
            if (found != split.end()) {
                m[i] = int(found->second);
                ++count;
            }
        }
        if (count == 0) {
            out.push_back(t);
        } else if (count == 3) {
            const auto ab = std::uint32_t(m[0]), bc = std::uint32_t(m[1]), ca = std::uint32_t(m[2]);
            out.insert(out.end(), {{v[0], ab, ca}, {ab, v[1], bc}, {ca, bc, v[2]}, {ab, bc, ca}});
        } else {
            const int i = m[0] >= 0 ? 0 : (m[1] >= 0 ? 1 : 2);
            const auto mid = std::uint32_t(m[i]);
            const std::uint32_t a = v[i], b = v[(i + 1) % 3], c = v[(i + 2) % 3];
            out.insert(out.end(), {{a, mid, c}, {mid, b, c}});
        }
    }
    mesh.triangles = std::move(out);
    return true;
}

} // namespace

glm::vec3 ZigzagBand::local(const glm::vec3& p) const
{
    const glm::vec3 d = p - centre;
    return {glm::dot(d, along), glm::dot(d, across()), glm::dot(d, normal)};
}

float ZigzagBand::middleAt(float v) const { return amplitude * triangleWave(v / period); }

float ZigzagBand::widthAt(float v) const
{
    return 0.5f * (narrowest + widest) +
           0.5f * (widest - narrowest) * triangleWave((v - widthPhase) / widthPeriod);
}

bool ZigzagBand::contains(const glm::vec3& p, float inset) const
{
    const glm::vec3 q = local(p);
    return std::abs(q.y) <= halfLength && std::abs(q.z) <= depth &&
           std::abs(q.x - middleAt(q.y)) <= 0.5f * widthAt(q.y) - inset;
}

std::pair<float, float> ZigzagBand::extentAlong(float vFrom, float vTo) const
{
    float lo = std::numeric_limits<float>::infinity(), hi = -lo;
    for (const float v : breaks(*this, vFrom, vTo)) {
        lo = std::min(lo, middleAt(v) - 0.5f * widthAt(v));
        hi = std::max(hi, middleAt(v) + 0.5f * widthAt(v));
    }
    return {lo, hi};
}

ZigzagBand zigzagAt(const glm::vec3& centre, const glm::vec3& normal, const glm::vec3& along)
{
    ZigzagBand band;
    band.centre = centre;
    band.normal = glm::normalize(normal);
    band.along = glm::normalize(along - glm::dot(along, band.normal) * band.normal);
    return band;
}

TriMesh withoutZigzag(const TriMesh& mesh, const ZigzagBand& band, float refineRadius, float finestEdge)
{
    TriMesh refined{mesh.positions, mesh.triangles, {}};
    for (int round = 0; round < 12 && refineOnce(refined, band.centre, refineRadius, finestEdge); ++round) {
    }
    // The band as convex pieces in (u, v), one between each two turns of its edges.
    const std::vector<float> vs = breaks(band, -band.halfLength, band.halfLength);
    std::vector<Polygon> pieces;
    for (std::size_t k = 0; k + 1 < vs.size(); ++k) {
        const float a = vs[k], b = vs[k + 1];
        const float ha = 0.5f * band.widthAt(a), hb = 0.5f * band.widthAt(b);
        pieces.push_back({{band.middleAt(a) - ha, a},
                          {band.middleAt(b) - hb, b},
                          {band.middleAt(b) + hb, b},
                          {band.middleAt(a) + ha, a}});
    }
    TriMesh cut;
    cut.positions = refined.positions;
    for (const glm::uvec3& t : refined.triangles) {
        const glm::vec3 a = band.local(refined.positions[t.x]), b = band.local(refined.positions[t.y]),
                        c = band.local(refined.positions[t.z]);
        const bool inDepth =
            std::min({a.z, b.z, c.z}) <= band.depth && std::max({a.z, b.z, c.z}) >= -band.depth;
        const Polygon seen{{a.x, a.y}, {b.x, b.y}, {c.x, c.y}};
        const bool meets = inDepth && std::any_of(pieces.begin(), pieces.end(),
                                                  [&](const Polygon& piece) { return overlap(seen, piece); });
        if (!meets) {
            cut.triangles.push_back(t);
        }
    }
    computeVertexNormals(cut);
    return cut;
}

} // namespace platefit::test
