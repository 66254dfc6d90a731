// The plate's centreline as the morphological closing of the bone path by a
// disk: the path is densified, developed into a plane curve (its bending about
// the plate's lateral axis kept), and a vertex is on the closing when the disk
// tangent to it on the outside holds no other vertex. Between such vertices the
// closing is the arc of the disk resting on both; arcs are mapped back into 3D
// with the frames of the two vertices they rest on.
#include "planning/plate_centreline.h"

#include <algorithm>
#include <cmath>

namespace platefit {

namespace {

// The centreline's point spacing: fine enough for a groove's rim (the walk
// itself steps 0.25 mm) and for chords to stay within kClearance of the arcs.
constexpr float kSpacing = 0.25f;
// A vertex this close inside the disk still counts as outside it: the chord
// error of kSpacing on a 1 mm circle, and the kinks of a mesh's facets.
constexpr float kClearance = 0.008f;

struct Developed {
    std::vector<BaselineSample> points;
    std::vector<glm::vec3> t, m;    // 3D tangent and section normal (perpendicular to t)
    std::vector<glm::vec2> q;       // the developed plane curve
    std::vector<glm::vec2> tau, nu; // its tangent and outward normal at each vertex
};

glm::vec3 unitOr(const glm::vec3& v, const glm::vec3& fallback)
{
    const float length = glm::length(v);
    return length > 1e-9f ? v / length : fallback;
}

std::vector<BaselineSample> densify(const std::vector<BaselineSample>& in)
{
    std::vector<BaselineSample> out{in.front()};
    for (std::size_t i = 1; i < in.size(); ++i) {
        const BaselineSample& a = in[i - 1];
        const BaselineSample& b = in[i];
        // The walk's own steps are a little over kSpacing: they stay whole.
        const int pieces = std::max(1, int(std::ceil(glm::distance(a.p, b.p) / kSpacing - 0.5f)));
        for (int k = 1; k <= pieces; ++k) {
            const float u = float(k) / float(pieces);
            out.push_back({glm::mix(a.p, b.p, u), unitOr(glm::mix(a.n, b.n, u), b.n), a.s + u * (b.s - a.s)});
        }
    }
    return out;
}

glm::vec2 unit2(float angle) { return {std::cos(angle), std::sin(angle)}; }

float cross2(const glm::vec2& a, const glm::vec2& b) { return a.x * b.y - a.y * b.x; }

Developed develop(std::vector<BaselineSample> points)
{
    Developed d;
    const std::size_t n = points.size();
    d.t.resize(n);
    d.m.resize(n);
    std::vector<glm::vec3> lateral(n);
    for (std::size_t j = 0; j < n; ++j) {
        const glm::vec3 nj = points[j].n;
        const glm::vec3 chord = points[std::min(j + 1, n - 1)].p - points[j == 0 ? 0 : j - 1].p;
        d.t[j] = unitOr(chord - glm::dot(chord, nj) * nj, j > 0 ? d.t[j - 1] : glm::vec3(1, 0, 0));
        lateral[j] = unitOr(glm::cross(d.t[j], nj), glm::vec3(0, 1, 0));
        d.m[j] = glm::cross(lateral[j], d.t[j]);
    }
    // Heading of each segment: turning toward the outward normal is positive.
    std::vector<float> heading(n - 1, 0.0f);
    for (std::size_t j = 1; j + 1 < n; ++j) {
        const glm::vec3 L = lateral[j];
        glm::vec3 a = points[j].p - points[j - 1].p, b = points[j + 1].p - points[j].p;
        a -= glm::dot(a, L) * L;
        b -= glm::dot(b, L) * L;
        const float turn = glm::length(a) > 1e-9f && glm::length(b) > 1e-9f
                               ? std::atan2(glm::dot(glm::cross(a, b), L), glm::dot(a, b))
                               : 0.0f;
        heading[j] = heading[j - 1] + turn;
    }
    d.q.assign(1, glm::vec2(0.0f));
    for (std::size_t j = 0; j + 1 < n; ++j) {
        d.q.push_back(d.q.back() + glm::distance(points[j].p, points[j + 1].p) * unit2(heading[j]));
    }
    for (std::size_t j = 0; j < n; ++j) {
        const float angle = j == 0       ? heading[0]
                            : j + 1 == n ? heading[n - 2]
                                         : 0.5f * (heading[j - 1] + heading[j]);
        d.tau.push_back(unit2(angle));
        d.nu.push_back({-std::sin(angle), std::cos(angle)});
    }
    d.points = std::move(points);
    return d;
}

// The developed vertices bucketed in square cells of the disk's radius, so the
// vertices a disk may hold are found among those of the cells it overlaps.
class PlaneGrid {
public:
    PlaneGrid(const std::vector<glm::vec2>& points, float cell) : m_cell(cell)
    {
        glm::vec2 hi = points.front();
        m_origin = points.front();
        for (const glm::vec2& p : points) {
            m_origin = glm::min(m_origin, p);
            hi = glm::max(hi, p);
        }
        // A path is tens of mm long; the cap only guards against a runaway one.
        m_cell = std::max(cell, std::max(hi.x - m_origin.x, hi.y - m_origin.y) / 256.0f);
        m_nx = int((hi.x - m_origin.x) / m_cell) + 1;
        m_ny = int((hi.y - m_origin.y) / m_cell) + 1;
        m_start.assign(std::size_t(m_nx * m_ny) + 1, 0);
        for (const glm::vec2& p : points) {
            ++m_start[cellOf(p) + 1];
        }
        for (std::size_t c = 1; c < m_start.size(); ++c) {
            m_start[c] += m_start[c - 1];
        }
        m_items.resize(points.size());
        std::vector<std::uint32_t> fill(m_start.begin(), m_start.end() - 1);
        for (std::size_t i = 0; i < points.size(); ++i) {
            m_items[fill[cellOf(points[i])]++] = std::uint32_t(i);
        }
    }

    // Calls visit(index) for every vertex of the cells the disk overlaps until it returns true.
    template <class Visit> bool any(const glm::vec2& centre, float radius, Visit visit) const
    {
        const int x0 = std::max(0, int((centre.x - radius - m_origin.x) / m_cell));
        const int y0 = std::max(0, int((centre.y - radius - m_origin.y) / m_cell));
        const int x1 = std::min(m_nx - 1, int((centre.x + radius - m_origin.x) / m_cell));
        const int y1 = std::min(m_ny - 1, int((centre.y + radius - m_origin.y) / m_cell));
        for (int y = y0; y <= y1; ++y) {
            for (int x = x0; x <= x1; ++x) {
                const std::size_t c = std::size_t(y * m_nx + x);
                for (std::uint32_t k = m_start[c]; k < m_start[c + 1]; ++k) {
                    if (visit(m_items[k])) {
                        return true;
                    }
                }
            }
        }
        return false;
    }

private:
    std::size_t cellOf(const glm::vec2& p) const
    {
        const int x = std::min(m_nx - 1, int((p.x - m_origin.x) / m_cell));
        const int y = std::min(m_ny - 1, int((p.y - m_origin.y) / m_cell));
        return std::size_t(y * m_nx + x);
    }

    float m_cell;
    glm::vec2 m_origin{0.0f};
    int m_nx = 1, m_ny = 1;
    std::vector<std::uint32_t> m_start, m_items;
};

// Which vertices the rolling disk touches: its tangent disk there holds no other
// vertex. Only vertices within the arc length a groove of the disk's size spans
// count: the developed curve of a path that wraps round a thin bone may cross
// itself far along.
std::vector<char> touchedVertices(const Developed& d, float radius)
{
    const std::size_t n = d.points.size();
    const float window = 8.0f * radius + 8.0f;
    const float inner = (radius - kClearance) * (radius - kClearance);
    const PlaneGrid grid(d.q, radius);
    std::vector<char> touched(n, 1);
    for (std::size_t k = 1; k + 1 < n; ++k) {
        const glm::vec2 centre = d.q[k] + radius * d.nu[k];
        touched[k] = !grid.any(centre, radius, [&](std::uint32_t j) {
            const glm::vec2 offset = d.q[j] - centre;
            return glm::dot(offset, offset) < inner && std::abs(d.points[j].s - d.points[k].s) <= window;
        });
    }
    return touched;
}

// The closing between two touched vertices: the disk resting on both (or, if
// they are farther apart than its diameter, their chord).
struct Arc {
    std::size_t a = 0, b = 0;
    bool straight = false;
    glm::vec2 centre{0.0f};
};

// Closes the run between touched vertices a and b; a vertex the arc would cut
// is made a touching one and both halves are closed again.
void closeRun(const Developed& d, float radius, std::size_t a, std::size_t b, std::vector<Arc>& arcs)
{
    const glm::vec2 chord = d.q[b] - d.q[a];
    const float length = glm::length(chord);
    if (b == a + 1 || length < 1e-6f) {
        return;
    }
    const glm::vec2 perp = glm::vec2(-chord.y, chord.x) / length; // the outward side of the chord
    Arc arc{a, b, length > 2.0f * radius, glm::vec2(0.0f)};
    if (!arc.straight) {
        arc.centre = 0.5f * (d.q[a] + d.q[b]) + std::sqrt(radius * radius - 0.25f * length * length) * perp;
    }
    float worst = kClearance;
    std::size_t cut = 0;
    for (std::size_t j = a + 1; j < b; ++j) {
        const float depth =
            arc.straight ? glm::dot(d.q[j] - d.q[a], perp) : radius - glm::distance(d.q[j], arc.centre);
        if (depth > worst) {
            worst = depth;
            cut = j;
        }
    }
    if (cut == 0) {
        arcs.push_back(arc);
        return;
    }
    closeRun(d, radius, a, cut, arcs);
    arcs.push_back({cut, cut, true, glm::vec2(0.0f)}); // marks the touched vertex, no arc
    closeRun(d, radius, cut, b, arcs);
}

CentrelinePoint onPath(const Developed& d, std::size_t k)
{
    return {d.points[k].p, d.m[k], d.t[k], 0.0f, d.points[k].s, true};
}

// A point of the developed plane near vertex k, carried into 3D by k's frame.
glm::vec3 mapPoint(const Developed& d, std::size_t k, const glm::vec2& x)
{
    const glm::vec2 offset = x - d.q[k];
    return d.points[k].p + glm::dot(offset, d.tau[k]) * d.t[k] + glm::dot(offset, d.nu[k]) * d.m[k];
}

glm::vec3 mapVector(const Developed& d, std::size_t k, const glm::vec2& v)
{
    return glm::dot(v, d.tau[k]) * d.t[k] + glm::dot(v, d.nu[k]) * d.m[k];
}

// The arc's inner points, blended between the frames of its two ends.
void appendArc(const Developed& d, const Arc& arc, float radius, std::vector<CentrelinePoint>& out)
{
    const glm::vec2 qa = d.q[arc.a], qb = d.q[arc.b];
    const glm::vec2 va = qa - arc.centre, vb = qb - arc.centre;
    const float sweep = arc.straight ? 0.0f : std::atan2(cross2(va, vb), glm::dot(va, vb));
    const float length = arc.straight ? glm::distance(qa, qb) : radius * std::abs(sweep);
    const int pieces = std::max(1, int(std::ceil(length / kSpacing)));
    const float startAngle = std::atan2(va.y, va.x);
    const glm::vec2 chord = qb - qa;
    const glm::vec2 perp = glm::normalize(glm::vec2(-chord.y, chord.x));
    for (int k = 1; k < pieces; ++k) {
        const float w = float(k) / float(pieces);
        glm::vec2 x = glm::mix(qa, qb, w), normal = perp;
        if (!arc.straight) {
            x = arc.centre + radius * unit2(startAngle + w * sweep);
            normal = (arc.centre - x) / radius;
        }
        const glm::vec3 p = (1.0f - w) * mapPoint(d, arc.a, x) + w * mapPoint(d, arc.b, x);
        const glm::vec3 n =
            unitOr((1.0f - w) * mapVector(d, arc.a, normal) + w * mapVector(d, arc.b, normal), d.m[arc.a]);
        const float s = d.points[arc.a].s + w * (d.points[arc.b].s - d.points[arc.a].s);
        out.push_back({p, n, n, 0.0f, s, false});
    }
}

// Tangents from the neighbours, normals perpendicular to them, arc length with
// sigma = 0 where s = 0.
void finish(std::vector<CentrelinePoint>& points)
{
    const std::size_t n = points.size();
    for (std::size_t j = 0; j < n; ++j) {
        const glm::vec3 chord = points[std::min(j + 1, n - 1)].p - points[j == 0 ? 0 : j - 1].p;
        const glm::vec3 normal = points[j].n;
        points[j].t =
            unitOr(chord - glm::dot(chord, normal) * normal, j > 0 ? points[j - 1].t : glm::vec3(1, 0, 0));
        points[j].n = unitOr(normal - glm::dot(normal, points[j].t) * points[j].t, normal);
        points[j].sigma = j == 0 ? 0.0f : points[j - 1].sigma + glm::distance(points[j - 1].p, points[j].p);
    }
    const float zero = sigmaOfS(points, 0.0f);
    for (CentrelinePoint& point : points) {
        point.sigma -= zero;
    }
}

// Index of the last point whose key is <= value (0 when none), for an ascending key.
template <class Key> std::size_t segmentOf(const std::vector<CentrelinePoint>& points, float value, Key key)
{
    const auto after = std::upper_bound(points.begin(), points.end(), value,
                                        [&](float v, const CentrelinePoint& p) { return v < key(p); });
    const std::size_t index = std::size_t(after - points.begin());
    return std::clamp<std::size_t>(index == 0 ? 0 : index - 1, 0, points.size() - 2);
}

template <class From, class To>
float convert(const std::vector<CentrelinePoint>& points, float value, From from, To to)
{
    if (points.size() < 2) {
        return value;
    }
    const std::size_t k = segmentOf(points, value, from);
    const float span = from(points[k + 1]) - from(points[k]);
    const float u = span > 0.0f ? (value - from(points[k])) / span : 0.0f;
    return to(points[k]) + u * (to(points[k + 1]) - to(points[k]));
}

} // namespace

std::vector<CentrelinePoint> closePath(const Baseline& baseline, float radius)
{
    const std::vector<BaselineSample>& source =
        baseline.trace.size() >= 2 ? baseline.trace : baseline.samples;
    std::vector<CentrelinePoint> out;
    if (source.size() < 2) {
        for (const BaselineSample& sample : source) {
            out.push_back({sample.p, sample.n, glm::vec3(1, 0, 0), 0.0f, sample.s, true});
        }
        return out;
    }
    const Developed d = develop(densify(source));
    const std::vector<char> touched = touchedVertices(d, radius);
    std::vector<Arc> arcs;
    for (std::size_t a = 0, b = 1; b < touched.size(); ++b) {
        if (touched[b]) {
            closeRun(d, radius, a, b, arcs);
            arcs.push_back({b, b, true, glm::vec2(0.0f)});
            a = b;
        }
    }
    out.push_back(onPath(d, 0));
    for (const Arc& arc : arcs) {
        if (arc.a == arc.b) {
            out.push_back(onPath(d, arc.b));
        } else {
            appendArc(d, arc, radius, out);
        }
    }
    finish(out);
    return out;
}

CentrelinePoint centrelineAt(const std::vector<CentrelinePoint>& centreline, float sigma)
{
    if (centreline.size() < 2) {
        return centreline.empty() ? CentrelinePoint{} : centreline.front();
    }
    const std::size_t k = segmentOf(centreline, sigma, [](const CentrelinePoint& p) { return p.sigma; });
    const CentrelinePoint& a = centreline[k];
    const CentrelinePoint& b = centreline[k + 1];
    const float u = std::clamp((sigma - a.sigma) / std::max(b.sigma - a.sigma, 1e-9f), 0.0f, 1.0f);
    CentrelinePoint point = a;
    point.p = glm::mix(a.p, b.p, u);
    point.t = unitOr(glm::mix(a.t, b.t, u), a.t);
    point.n = glm::mix(a.n, b.n, u);
    point.n = unitOr(point.n - glm::dot(point.n, point.t) * point.t, a.n);
    point.sigma = glm::mix(a.sigma, b.sigma, u);
    point.s = glm::mix(a.s, b.s, u);
    point.onPath = a.onPath && b.onPath;
    return point;
}

float sigmaOfS(const std::vector<CentrelinePoint>& centreline, float s)
{
    return convert(
        centreline, s, [](const CentrelinePoint& p) { return p.s; },
        [](const CentrelinePoint& p) { return p.sigma; });
}

float sOfSigma(const std::vector<CentrelinePoint>& centreline, float sigma)
{
    return convert(
        centreline, sigma, [](const CentrelinePoint& p) { return p.sigma; },
        [](const CentrelinePoint& p) { return p.s; });
}

} // namespace platefit
