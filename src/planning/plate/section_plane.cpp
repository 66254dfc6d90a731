// Developing a curve on the bone into its section plane: the heading of each
// segment turns by the angle between it and the next about the local lateral
// axis (tangent x normal), so the plane curve keeps the bending a plate feels
// and drops its twist and in-plane turns.
#include "planning/plate/detail/section_plane.h"

#include <algorithm>
#include <cmath>

#include "mesh/unit_vector.h"

namespace platefit {

DevelopedCurve developCurve(const std::vector<glm::vec3>& points, const std::vector<glm::vec3>& normals)
{
    DevelopedCurve d;
    const std::size_t n = points.size();
    d.p = points;
    d.t.resize(n);
    d.m.resize(n);
    std::vector<glm::vec3> lateral(n);
    for (std::size_t j = 0; j < n; ++j) {
        const glm::vec3 nj = normals[j];
        const glm::vec3 chord = points[std::min(j + 1, n - 1)] - points[j == 0 ? 0 : j - 1];
        d.t[j] = unitOr(perpendicularTo(chord, nj), j > 0 ? d.t[j - 1] : glm::vec3(1, 0, 0));
        lateral[j] = unitOr(glm::cross(d.t[j], nj), glm::vec3(0, 1, 0));
        d.m[j] = glm::cross(lateral[j], d.t[j]);
    }
    // Heading of each segment: turning toward the outward normal is positive.
    std::vector<float> heading(n - 1, 0.0f);
    for (std::size_t j = 1; j + 1 < n; ++j) {
        const glm::vec3 L = lateral[j];
        glm::vec3 a = points[j] - points[j - 1], b = points[j + 1] - points[j];
        a = perpendicularTo(a, L);
        b = perpendicularTo(b, L);
        const float turn = glm::length(a) > 1e-9f && glm::length(b) > 1e-9f
                               ? std::atan2(glm::dot(glm::cross(a, b), L), glm::dot(a, b))
                               : 0.0f;
        heading[j] = heading[j - 1] + turn;
    }
    d.q.assign(1, glm::vec2(0.0f));
    for (std::size_t j = 0; j + 1 < n; ++j) {
        d.q.push_back(d.q.back() + glm::distance(points[j], points[j + 1]) * unit2(heading[j]));
    }
    for (std::size_t j = 0; j < n; ++j) {
        const float angle = j == 0       ? heading[0]
                            : j + 1 == n ? heading[n - 2]
                                         : 0.5f * (heading[j - 1] + heading[j]);
        d.tau.push_back(unit2(angle));
        d.nu.push_back(leftOf(d.tau.back()));
    }
    return d;
}

glm::vec3 mapPoint(const DevelopedCurve& curve, std::size_t k, const glm::vec2& x)
{
    return curve.p[k] + mapVector(curve, k, x - curve.q[k]);
}

glm::vec3 mapVector(const DevelopedCurve& curve, std::size_t k, const glm::vec2& v)
{
    return glm::dot(v, curve.tau[k]) * curve.t[k] + glm::dot(v, curve.nu[k]) * curve.m[k];
}

PlaneGrid::PlaneGrid(const std::vector<glm::vec2>& points, float cell) : m_cell(cell)
{
    glm::vec2 hi = points.front();
    m_origin = points.front();
    for (const glm::vec2& p : points) {
        m_origin = glm::min(m_origin, p);
        hi = glm::max(hi, p);
    }
    // A curve is tens of mm long; the cap only guards against a runaway one.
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

std::size_t PlaneGrid::cellOf(const glm::vec2& p) const
{
    const int x = std::min(m_nx - 1, int((p.x - m_origin.x) / m_cell));
    const int y = std::min(m_ny - 1, int((p.y - m_origin.y) / m_cell));
    return std::size_t(y * m_nx + x);
}

} // namespace platefit
