// The centreline's plane: its untwisted frame, its development, and the
// nearest-point frames that carry places of the plane back onto the bone.
#include "planning/plate/detail/centreline_plane.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "mesh/unit_vector.h"
#include "planning/plate/detail/plane_closing.h"

namespace platefit {

namespace {

// A heading is read off a chord of the centreline this far either side.
constexpr float kHeadingHalfChord = 0.5f; // mm
// The curve places are carried back by has points this far apart on its arcs.
constexpr float kMapSpacing = 0.25f; // mm

// The normals of the centreline's frame carried from the point nearest
// `middle` without twist: each lateral axis is the previous one made
// perpendicular to the new tangent.
std::vector<glm::vec3> untwistedNormals(const std::vector<CentrelinePoint>& centreline, float middle)
{
    const std::size_t n = centreline.size();
    std::size_t start = 0;
    for (std::size_t j = 1; j < n; ++j) {
        if (std::abs(centreline[j].sigma - middle) < std::abs(centreline[start].sigma - middle)) {
            start = j;
        }
    }
    std::vector<glm::vec3> lateral(n);
    lateral[start] = unitOr(glm::cross(centreline[start].t, centreline[start].n), glm::vec3(0, 1, 0));
    const auto carry = [&](std::size_t from, std::size_t to) {
        const glm::vec3 t = centreline[to].t, l = lateral[from];
        lateral[to] = unitOr(perpendicularTo(l, t), l);
    };
    for (std::size_t j = start; j + 1 < n; ++j) {
        carry(j, j + 1);
    }
    for (std::size_t j = start; j > 0; --j) {
        carry(j, j - 1);
    }
    std::vector<glm::vec3> normals(n);
    for (std::size_t j = 0; j < n; ++j) {
        normals[j] = glm::cross(lateral[j], centreline[j].t);
    }
    return normals;
}

template <class T>
std::vector<T> field(const std::vector<CentrelinePoint>& points, T CentrelinePoint::*member)
{
    std::vector<T> values;
    values.reserve(points.size());
    for (const CentrelinePoint& point : points) {
        values.push_back(point.*member);
    }
    return values;
}

} // namespace

CentrelinePlane::CentrelinePlane(const std::vector<CentrelinePoint>& centreline, float middle,
                                 float mapRadius)
    : m_centreline(centreline), m_normals(untwistedNormals(centreline, middle)),
      m_sigma(field(centreline, &CentrelinePoint::sigma)),
      m_curve(developCurve(field(centreline, &CentrelinePoint::p), m_normals)),
      m_plane(m_curve.q, m_curve.nu, m_sigma), m_map(mapCurve(mapRadius))
{
}

CentrelinePlane::MapPoint CentrelinePlane::onCurve(std::size_t k) const
{
    return {m_curve.q[k], m_curve.p[k], m_curve.t[k], m_curve.m[k], m_centreline[k].n, m_sigma[k]};
}

std::vector<CentrelinePlane::MapPoint> CentrelinePlane::mapCurve(float radius) const
{
    std::vector<MapPoint> map{onCurve(0)};
    for (const ClosingPiece& piece : closeCurve(m_curve.q, m_curve.nu, m_sigma, radius)) {
        if (piece.a == piece.b) {
            map.push_back(onCurve(piece.b));
            continue;
        }
        const MapPoint a = onCurve(piece.a), b = onCurve(piece.b);
        for (const ClosingPoint& point : innerPoints(m_curve.q, piece, radius, kMapSpacing)) {
            const float w = point.w;
            const glm::vec2 along(point.normal.y, -point.normal.x);
            const auto blend = [&](const glm::vec3& fromA, const glm::vec3& fromB) {
                return (1.0f - w) * fromA + w * fromB;
            };
            map.push_back(
                {point.x, blend(mapPoint(m_curve, piece.a, point.x), mapPoint(m_curve, piece.b, point.x)),
                 unitOr(blend(mapVector(m_curve, piece.a, along), mapVector(m_curve, piece.b, along)), a.t),
                 unitOr(blend(mapVector(m_curve, piece.a, point.normal),
                              mapVector(m_curve, piece.b, point.normal)),
                        a.n),
                 unitOr(blend(a.boneNormal, b.boneNormal), a.boneNormal), glm::mix(a.sigma, b.sigma, w)});
        }
    }
    return map;
}

CentrelineFrame CentrelinePlane::frameNear(const glm::vec2& y) const
{
    std::size_t j = 0;
    float u = 0.0f, nearest = std::numeric_limits<float>::max();
    for (std::size_t k = 0; k + 1 < m_map.size(); ++k) {
        const glm::vec2 ab = m_map[k + 1].q - m_map[k].q;
        const float length2 = glm::dot(ab, ab);
        const float w =
            length2 > 0.0f ? std::clamp(glm::dot(y - m_map[k].q, ab) / length2, 0.0f, 1.0f) : 0.0f;
        const float distance = glm::distance(y, m_map[k].q + w * ab);
        if (distance < nearest) {
            j = k;
            u = w;
            nearest = distance;
        }
    }
    const MapPoint &a = m_map[j], &b = m_map[j + 1];
    CentrelineFrame frame;
    const glm::vec2 ab = b.q - a.q;
    frame.along = glm::length(ab) > 0.0f ? glm::normalize(ab) : glm::vec2(1.0f, 0.0f);
    frame.foot = a.q + u * ab;
    frame.footPoint = glm::mix(a.p, b.p, u);
    frame.tangent = unitOr(b.p - a.p, a.t);
    const auto across = [&](const glm::vec3& v) { return unitOr(perpendicularTo(v, frame.tangent), v); };
    frame.normal = across(glm::mix(a.n, b.n, u));
    frame.boneNormal = across(glm::mix(a.boneNormal, b.boneNormal, u));
    frame.sigma = glm::mix(a.sigma, b.sigma, u) + glm::dot(y - frame.foot, frame.along);
    return frame;
}

float CentrelinePlane::headingAt(float sigma) const { return m_plane.chordHeading(sigma, kHeadingHalfChord); }

} // namespace platefit
