// Closing a plane curve: a vertex is on the closing when the disk tangent to
// it on the outside holds no other vertex; between two such vertices the arc
// of the disk resting on both is the closing, unless it would cut a vertex,
// which is then made a touching one and both halves are closed again.
#include "planning/plate/detail/plane_closing.h"

#include <algorithm>
#include <cmath>

#include "planning/plate/detail/section_plane.h"

namespace platefit {

namespace {

std::vector<char> touchedVertices(const std::vector<glm::vec2>& q, const std::vector<glm::vec2>& nu,
                                  const std::vector<float>& s, float radius)
{
    const std::size_t n = q.size();
    const float window = 8.0f * radius + 8.0f;
    const float inner = (radius - kClosingClearance) * (radius - kClosingClearance);
    const PlaneGrid grid(q, 0.5f * radius);
    std::vector<char> touched(n, 1);
    for (std::size_t k = 1; k + 1 < n; ++k) {
        const glm::vec2 centre = q[k] + radius * nu[k];
        touched[k] = !grid.any(centre, radius, [&](std::uint32_t j) {
            const glm::vec2 offset = q[j] - centre;
            return glm::dot(offset, offset) < inner && std::abs(s[j] - s[k]) <= window;
        });
    }
    return touched;
}

void closeRun(const std::vector<glm::vec2>& q, float radius, std::size_t a, std::size_t b,
              std::vector<ClosingPiece>& pieces)
{
    const glm::vec2 chord = q[b] - q[a];
    const float length = glm::length(chord);
    if (b == a + 1 || length < 1e-6f) {
        return;
    }
    const glm::vec2 perp = leftOf(chord) / length; // the outward side of the chord
    ClosingPiece piece{a, b, length > 2.0f * radius, glm::vec2(0.0f)};
    if (!piece.straight) {
        piece.centre = 0.5f * (q[a] + q[b]) + std::sqrt(radius * radius - 0.25f * length * length) * perp;
    }
    float worst = kClosingClearance;
    std::size_t cut = 0;
    for (std::size_t j = a + 1; j < b; ++j) {
        const float depth =
            piece.straight ? glm::dot(q[j] - q[a], perp) : radius - glm::distance(q[j], piece.centre);
        if (depth > worst) {
            worst = depth;
            cut = j;
        }
    }
    if (cut == 0) {
        pieces.push_back(piece);
        return;
    }
    closeRun(q, radius, a, cut, pieces);
    pieces.push_back({cut, cut, true, glm::vec2(0.0f)});
    closeRun(q, radius, cut, b, pieces);
}

} // namespace

std::vector<ClosingPiece> closeCurve(const std::vector<glm::vec2>& q, const std::vector<glm::vec2>& nu,
                                     const std::vector<float>& s, float radius)
{
    const std::vector<char> touched = touchedVertices(q, nu, s, radius);
    std::vector<ClosingPiece> pieces;
    for (std::size_t a = 0, b = 1; b < touched.size(); ++b) {
        if (touched[b]) {
            closeRun(q, radius, a, b, pieces);
            pieces.push_back({b, b, true, glm::vec2(0.0f)});
            a = b;
        }
    }
    return pieces;
}

std::vector<ClosingPoint> innerPoints(const std::vector<glm::vec2>& q, const ClosingPiece& piece,
                                      float radius, float spacing)
{
    std::vector<ClosingPoint> points;
    const glm::vec2 qa = q[piece.a], qb = q[piece.b];
    const glm::vec2 va = qa - piece.centre, vb = qb - piece.centre;
    const float sweep = piece.straight ? 0.0f : std::atan2(cross2(va, vb), glm::dot(va, vb));
    const float length = piece.straight ? glm::distance(qa, qb) : radius * std::abs(sweep);
    const int count = std::max(1, int(std::ceil(length / spacing)));
    const float startAngle = std::atan2(va.y, va.x);
    const glm::vec2 perp = glm::normalize(leftOf(qb - qa));
    for (int k = 1; k < count; ++k) {
        const float w = float(k) / float(count);
        ClosingPoint point{glm::mix(qa, qb, w), perp, w};
        if (!piece.straight) {
            point.x = piece.centre + radius * unit2(startAngle + w * sweep);
            point.normal = (piece.centre - point.x) / radius;
        }
        points.push_back(point);
    }
    return points;
}

} // namespace platefit
