// A plane curve as an obstacle: its segments, cut into pieces no longer than
// a grid cell, bucketed by their pieces' middles, so the segments near a point
// are found among the few cells around it however long a segment is (a run-on
// end, a chord across a gap).
#include "planning/plate/detail/plane_curve.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "planning/plate/detail/plane_closing.h"

namespace platefit {

namespace {

constexpr float kCell = 0.5f; // mm

// The middles of the segments' pieces (each segment cut into pieces no longer
// than `cell`), and the segment of each.
struct SegmentPieces {
    std::vector<glm::vec2> middles;
    std::vector<std::uint32_t> segment;
};

SegmentPieces piecesOf(const std::vector<glm::vec2>& q, float cell)
{
    SegmentPieces pieces;
    for (std::size_t j = 0; j + 1 < q.size(); ++j) {
        const int count = std::max(1, int(std::ceil(glm::distance(q[j], q[j + 1]) / cell)));
        for (int k = 0; k < count; ++k) {
            pieces.middles.push_back(glm::mix(q[j], q[j + 1], (float(k) + 0.5f) / float(count)));
            pieces.segment.push_back(std::uint32_t(j));
        }
    }
    return pieces;
}

} // namespace

PlaneCurve::PlaneCurve(std::vector<glm::vec2> q, std::vector<glm::vec2> nu, std::vector<float> sigma)
    : m_q(std::move(q)), m_nu(std::move(nu)), m_sigma(std::move(sigma)), m_grid([&] {
          SegmentPieces pieces = piecesOf(m_q, kCell);
          m_segmentOf = std::move(pieces.segment); // declared before m_grid: already constructed
          return PlaneGrid(pieces.middles, kCell);
      }())
{
}

std::optional<PlaneCurve::Nearest> PlaneCurve::nearest(const glm::vec2& y, float reach) const
{
    Nearest best{0, 0.0f, std::numeric_limits<float>::max()};
    // Every point of a piece is within half a cell of its middle: once the
    // rings have covered the best distance and half a cell, none is nearer.
    m_grid.outward(
        y, reach + 0.5f * kCell,
        [&](std::uint32_t piece) {
            const std::uint32_t j = m_segmentOf[piece];
            const glm::vec2 a = m_q[j], ab = m_q[j + 1] - a;
            const float length2 = glm::dot(ab, ab);
            const float u = length2 > 0.0f ? std::clamp(glm::dot(y - a, ab) / length2, 0.0f, 1.0f) : 0.0f;
            const float distance = glm::distance(y, a + u * ab);
            if (distance < best.distance) {
                best = {j, u, distance};
            }
        },
        [&](float reached) { return best.distance + 0.5f * kCell <= reached; });
    if (best.distance > reach) {
        return std::nullopt;
    }
    return best;
}

std::optional<float> PlaneCurve::signedDistance(const glm::vec2& y, float reach) const
{
    const std::optional<Nearest> found = nearest(y, reach);
    if (!found) {
        return std::nullopt;
    }
    const std::size_t j = found->segment;
    const glm::vec2 foot = glm::mix(m_q[j], m_q[j + 1], found->u);
    // At a vertex two segments meet at, its own normal tells the side.
    const glm::vec2 outward = found->u <= 0.0f   ? m_nu[j]
                              : found->u >= 1.0f ? m_nu[j + 1]
                                                 : leftOf(m_q[j + 1] - m_q[j]);
    return glm::dot(y - foot, outward) < 0.0f ? -found->distance : found->distance;
}

std::optional<float> PlaneCurve::stationNear(const glm::vec2& y, float reach) const
{
    const std::optional<Nearest> found = nearest(y, reach);
    if (!found) {
        return std::nullopt;
    }
    return glm::mix(m_sigma[found->segment], m_sigma[found->segment + 1], found->u);
}

glm::vec2 PlaneCurve::pointAt(float s) const
{
    const auto [j, u] = segmentAt(s);
    return glm::mix(m_q[j], m_q[j + 1], u);
}

float PlaneCurve::chordHeading(float s, float half) const
{
    const glm::vec2 d = pointAt(s + half) - pointAt(s - half);
    return std::atan2(d.y, d.x);
}

std::pair<std::size_t, float> PlaneCurve::segmentAt(float s) const
{
    const auto after = std::upper_bound(m_sigma.begin(), m_sigma.end(), s);
    const std::size_t j =
        std::clamp<std::size_t>(std::size_t(after - m_sigma.begin()), 1, m_sigma.size() - 1) - 1;
    const float span = m_sigma[j + 1] - m_sigma[j];
    return {j, span > 0.0f ? std::clamp((s - m_sigma[j]) / span, 0.0f, 1.0f) : 0.0f};
}

PlaneCurve flatPieceMiddles(const PlaneCurve& curve, float half)
{
    std::vector<glm::vec2> points = curve.points();
    for (std::size_t j = 0; j < points.size(); ++j) {
        const float s = curve.sigma()[j];
        const glm::vec2 middle = 0.5f * (curve.pointAt(s - half) + curve.pointAt(s + half));
        points[j] += std::max(0.0f, glm::dot(middle - points[j], curve.normals()[j])) * curve.normals()[j];
    }
    return PlaneCurve(std::move(points), curve.normals(), curve.sigma());
}

PlaneCurve runOn(const PlaneCurve& curve, float length, float spacing)
{
    const std::vector<glm::vec2>& q = curve.points();
    const std::vector<glm::vec2>& nu = curve.normals();
    const std::vector<float>& sigma = curve.sigma();
    const std::size_t n = q.size();
    const int pieces = std::max(1, int(std::ceil(length / spacing)));
    const glm::vec2 back = glm::normalize(q[0] - q[1]), ahead = glm::normalize(q[n - 1] - q[n - 2]);
    std::vector<glm::vec2> points, normals;
    std::vector<float> along;
    for (int k = pieces; k >= 1; --k) {
        const float d = length * float(k) / float(pieces);
        points.push_back(q[0] + d * back);
        normals.push_back(nu[0]);
        along.push_back(sigma[0] - d);
    }
    points.insert(points.end(), q.begin(), q.end());
    normals.insert(normals.end(), nu.begin(), nu.end());
    along.insert(along.end(), sigma.begin(), sigma.end());
    for (int k = 1; k <= pieces; ++k) {
        const float d = length * float(k) / float(pieces);
        points.push_back(q[n - 1] + d * ahead);
        normals.push_back(nu[n - 1]);
        along.push_back(sigma[n - 1] + d);
    }
    return PlaneCurve(std::move(points), std::move(normals), std::move(along));
}

PlaneCurve closedWith(const PlaneCurve& curve, float radius, float spacing)
{
    const std::vector<glm::vec2>& q = curve.points();
    const std::vector<glm::vec2>& nu = curve.normals();
    const std::vector<float>& sigma = curve.sigma();
    std::vector<glm::vec2> points{q.front()}, normals{nu.front()};
    std::vector<float> along{sigma.front()};
    for (const ClosingPiece& piece : closeCurve(q, nu, sigma, radius)) {
        if (piece.a == piece.b) {
            points.push_back(q[piece.b]);
            normals.push_back(nu[piece.b]);
            along.push_back(sigma[piece.b]);
            continue;
        }
        for (const ClosingPoint& point : innerPoints(q, piece, radius, spacing)) {
            points.push_back(point.x);
            normals.push_back(point.normal);
            along.push_back(glm::mix(sigma[piece.a], sigma[piece.b], point.w));
        }
    }
    return PlaneCurve(std::move(points), std::move(normals), std::move(along));
}

} // namespace platefit
