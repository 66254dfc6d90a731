// The plate's centreline as the morphological closing of the bone path by a
// disk: the path is densified, developed into a plane curve (its bending about
// the plate's lateral axis kept), lifted by the bone's rise across the plate,
// and closed in that plane (plane_closing.h); the closing's arcs are mapped
// back into 3D with the frames of the two vertices they rest on.
#include "planning/plate/plate_centreline.h"

#include <algorithm>
#include <cmath>

#include "mesh/unit_vector.h"
#include "planning/plate/detail/bone_envelope.h"
#include "planning/plate/detail/plane_closing.h"
#include "planning/plate/detail/section_plane.h"

namespace platefit {

namespace {

// The centreline's point spacing: fine enough for a groove's rim (the walk
// itself steps 0.25 mm) and for chords to stay within kClosingClearance of the arcs.
constexpr float kSpacing = 0.25f;

// The densified path developed into its section plane, each vertex lifted by
// the bone's rise beside it (bone_envelope.h) in 3D and in the plane alike.
struct Developed {
    std::vector<BaselineSample> points;
    DevelopedCurve curve;
    std::vector<RestAcross> rest;
};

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

Developed develop(std::vector<BaselineSample> points, const Surface* surface, float halfWidth)
{
    std::vector<glm::vec3> positions, normals;
    for (const BaselineSample& point : points) {
        positions.push_back(point.p);
        normals.push_back(point.n);
    }
    Developed d{std::move(points), developCurve(positions, normals), {}};
    d.rest = surface ? restAcross(*surface, d.curve, halfWidth) : std::vector<RestAcross>(d.points.size());
    for (std::size_t k = 0; k < d.rest.size(); ++k) {
        d.curve.p[k] += d.rest[k].rise * d.curve.m[k];
        d.curve.q[k] += d.rest[k].rise * d.curve.nu[k];
        d.points[k].p = d.curve.p[k];
    }
    return d;
}

// A vector at vertex k turned about its tangent as a plate resting there across the path is.
glm::vec3 restingTurn(const Developed& d, std::size_t k, const glm::vec3& v)
{
    const float tilt = d.rest[k].tilt;
    const glm::vec3 t = d.curve.t[k];
    return std::cos(tilt) * v + std::sin(tilt) * glm::cross(t, v) +
           (1.0f - std::cos(tilt)) * glm::dot(t, v) * t;
}

CentrelinePoint onPath(const Developed& d, std::size_t k)
{
    return {d.points[k].p, restingTurn(d, k, d.curve.m[k]), d.curve.t[k], 0.0f,
            d.points[k].s, d.rest[k].rise == 0.0f};
}

// The piece's inner points, blended between the frames of its two ends.
void appendPiece(const Developed& d, const ClosingPiece& piece, float radius,
                 std::vector<CentrelinePoint>& out)
{
    for (const ClosingPoint& point : innerPoints(d.curve.q, piece, radius, kSpacing)) {
        const float w = point.w;
        const glm::vec3 p =
            (1.0f - w) * mapPoint(d.curve, piece.a, point.x) + w * mapPoint(d.curve, piece.b, point.x);
        const glm::vec3 n =
            unitOr((1.0f - w) * restingTurn(d, piece.a, mapVector(d.curve, piece.a, point.normal)) +
                       w * restingTurn(d, piece.b, mapVector(d.curve, piece.b, point.normal)),
                   d.curve.m[piece.a]);
        const float s = d.points[piece.a].s + w * (d.points[piece.b].s - d.points[piece.a].s);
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
        points[j].t = unitOr(perpendicularTo(chord, normal), j > 0 ? points[j - 1].t : glm::vec3(1, 0, 0));
        points[j].n = unitOr(perpendicularTo(normal, points[j].t), normal);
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

std::vector<CentrelinePoint> closePath(const Baseline& baseline, float radius, const Surface* surface,
                                       float halfWidth)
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
    const Developed d = develop(densify(source), surface, halfWidth);
    std::vector<float> along;
    for (const BaselineSample& point : d.points) {
        along.push_back(point.s);
    }
    out.push_back(onPath(d, 0));
    for (const ClosingPiece& piece : closeCurve(d.curve.q, d.curve.nu, along, radius)) {
        if (piece.a == piece.b) {
            out.push_back(onPath(d, piece.b));
        } else {
            appendPiece(d, piece, radius, out);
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
    point.n = unitOr(perpendicularTo(point.n, point.t), a.n);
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
