// The plane a plate bends in: a curve on the bone (the bone path, or the
// plate's centreline) developed into a plane curve, its bending about the
// plate's lateral axis kept and its twist and in-plane turns taken out. Each
// point keeps its 3D frame, so points of the plane near it map back onto the
// bone. The plate's shape is worked out in this plane (plate_centreline.h,
// plate_chain.h).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

namespace platefit {

struct DevelopedCurve {
    std::vector<glm::vec3> p;       // the 3D points
    std::vector<glm::vec3> t, m;    // 3D tangent and section normal (away from the bone, perpendicular to t)
    std::vector<glm::vec2> q;       // the plane curve
    std::vector<glm::vec2> tau, nu; // its unit tangent and outward normal (nu is tau turned +90 degrees)
};

// Develops the polyline `points` with the bone's normals there (unit, away
// from the bone). Needs at least two points.
DevelopedCurve developCurve(const std::vector<glm::vec3>& points, const std::vector<glm::vec3>& normals);

// A point of the plane near point k, carried into 3D by k's frame; and a vector.
glm::vec3 mapPoint(const DevelopedCurve& curve, std::size_t k, const glm::vec2& x);
glm::vec3 mapVector(const DevelopedCurve& curve, std::size_t k, const glm::vec2& v);

inline glm::vec2 unit2(float angle) { return {std::cos(angle), std::sin(angle)}; }
inline float cross2(const glm::vec2& a, const glm::vec2& b) { return a.x * b.y - a.y * b.x; }
inline glm::vec2 leftOf(const glm::vec2& v) { return {-v.y, v.x}; }

// Points of the plane bucketed in square cells, so the points near a place are
// found among those of the cells around it.
class PlaneGrid {
public:
    PlaneGrid(const std::vector<glm::vec2>& points, float cell);

    // Calls visit(index) for every point of the cells the disk overlaps until it returns true.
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

    // Calls visit(index) for the points of the cells around `centre`, square
    // ring by ring of cells outward, until the rings reach past `radius` or
    // done(reached) is true: every point within `reached` of the centre has
    // been visited by then.
    template <class Visit, class Done>
    void outward(const glm::vec2& centre, float radius, Visit visit, Done done) const
    {
        const glm::vec2 at = (centre - m_origin) / m_cell;
        const int cx = int(std::floor(at.x)), cy = int(std::floor(at.y));
        const auto cell = [&](int x, int y) {
            if (x < 0 || y < 0 || x >= m_nx || y >= m_ny) {
                return;
            }
            const std::size_t c = std::size_t(y * m_nx + x);
            for (std::uint32_t k = m_start[c]; k < m_start[c + 1]; ++k) {
                visit(m_items[k]);
            }
        };
        for (int ring = 0; float(ring - 1) * m_cell <= radius; ++ring) {
            if (ring == 0) {
                cell(cx, cy);
            }
            for (int d = -ring; d < ring; ++d) { // the ring's four sides, each corner once
                cell(cx + d, cy - ring);
                cell(cx + ring, cy + d);
                cell(cx - d, cy + ring);
                cell(cx - ring, cy - d);
            }
            if (done(float(ring) * m_cell)) {
                return;
            }
        }
    }

private:
    std::size_t cellOf(const glm::vec2& p) const;

    float m_cell;
    glm::vec2 m_origin{0.0f};
    int m_nx = 1, m_ny = 1;
    std::vector<std::uint32_t> m_start, m_items;
};

} // namespace platefit
