// The centreline's plane: its untwisted frame, its development, and the
// nearest-point frames that carry places of the plane back onto the bone.
#include "planning/centreline_plane.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "geometry/unit_vector.h"

namespace platefit {

namespace {

// A heading is read off a chord of the centreline this far either side.
constexpr float kHeadingHalfChord = 0.5f; // mm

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
        lateral[to] = unitOr(l - glm::dot(l, t) * t, l);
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

template <class T> std::vector<T> field(const std::vector<CentrelinePoint>& points, T CentrelinePoint::*member)
{
    std::vector<T> values;
    values.reserve(points.size());
    for (const CentrelinePoint& point : points) {
        values.push_back(point.*member);
    }
    return values;
}

} // namespace

CentrelinePlane::CentrelinePlane(const std::vector<CentrelinePoint>& centreline, float middle)
    : m_centreline(centreline), m_normals(untwistedNormals(centreline, middle)),
      m_sigma(field(centreline, &CentrelinePoint::sigma)),
      m_curve(developCurve(field(centreline, &CentrelinePoint::p), m_normals)), m_plane(m_curve.q, m_curve.nu, m_sigma)
{
}

CentrelineFrame CentrelinePlane::frameNear(const glm::vec2& y) const
{
    const std::vector<glm::vec2>& q = m_curve.q;
    std::size_t j = 0;
    float u = 0.0f, nearest = std::numeric_limits<float>::max();
    for (std::size_t k = 0; k + 1 < q.size(); ++k) {
        const glm::vec2 ab = q[k + 1] - q[k];
        const float length2 = glm::dot(ab, ab);
        const float w = length2 > 0.0f ? std::clamp(glm::dot(y - q[k], ab) / length2, 0.0f, 1.0f) : 0.0f;
        const float distance = glm::distance(y, q[k] + w * ab);
        if (distance < nearest) {
            j = k;
            u = w;
            nearest = distance;
        }
    }
    const CentrelinePoint &a = m_centreline[j], &b = m_centreline[j + 1];
    CentrelineFrame frame;
    const glm::vec2 ab = q[j + 1] - q[j];
    frame.along = glm::length(ab) > 0.0f ? glm::normalize(ab) : glm::vec2(1.0f, 0.0f);
    frame.foot = q[j] + u * ab;
    frame.footPoint = glm::mix(a.p, b.p, u);
    frame.tangent = unitOr(b.p - a.p, a.t);
    const auto across = [&](const glm::vec3& v) {
        return unitOr(v - glm::dot(v, frame.tangent) * frame.tangent, v);
    };
    frame.normal = across(glm::mix(m_normals[j], m_normals[j + 1], u));
    frame.boneNormal = across(glm::mix(a.n, b.n, u));
    frame.sigma = glm::mix(m_sigma[j], m_sigma[j + 1], u) + glm::dot(y - frame.foot, frame.along);
    return frame;
}

float CentrelinePlane::headingAt(float sigma) const { return m_plane.chordHeading(sigma, kHeadingHalfChord); }

} // namespace platefit
