// A curve of the section plane that a plate's chain is laid on: how far a
// point is from it and on which side (positive outside, to the left of its
// direction), its point and heading by arc length, and the curve the chain can
// follow with its rings' centres on it.
#pragma once

#include <optional>
#include <utility>
#include <vector>

#include "planning/plate/detail/section_plane.h"

namespace platefit {

class PlaneCurve {
public:
    // Points q with outward normals nu and arc lengths sigma (ascending).
    PlaneCurve(std::vector<glm::vec2> q, std::vector<glm::vec2> nu, std::vector<float> sigma);

    const std::vector<glm::vec2>& points() const { return m_q; }
    const std::vector<glm::vec2>& normals() const { return m_nu; }
    const std::vector<float>& sigma() const { return m_sigma; }

    // The signed distance to the curve; empty when it is farther than `reach`.
    std::optional<float> signedDistance(const glm::vec2& y, float reach) const;
    // The arc length of the curve's point nearest y within `reach` (empty when there is none).
    std::optional<float> stationNear(const glm::vec2& y, float reach) const;

    // The point at arc length s (clamped to the ends), and the heading of the
    // chord from s - half to s + half: the way a flat piece that long lies on it.
    glm::vec2 pointAt(float s) const;
    float chordHeading(float s, float half) const;

private:
    struct Nearest {
        std::size_t segment = 0;
        float u = 0.0f;
        float distance = 0.0f;
    };
    std::optional<Nearest> nearest(const glm::vec2& y, float reach) const;
    std::pair<std::size_t, float> segmentAt(float s) const;

    std::vector<glm::vec2> m_q;
    std::vector<glm::vec2> m_nu;
    std::vector<float> m_sigma;
    std::vector<std::uint32_t> m_segmentOf; // each piece's segment (before m_grid, which fills it)
    PlaneGrid m_grid;                       // of the middles of the segments' pieces
};

// Where the middle of a flat piece of half-length `half`, pressed onto the curve
// over each of its points, comes to lie: on the point where the curve is
// convex, above it where the piece rests on its ends.
PlaneCurve flatPieceMiddles(const PlaneCurve& curve, float half);

// The curve gone on straight along its end tangents by `length` at each end,
// points `spacing` apart: beyond where it was traced the bone is taken to go on.
PlaneCurve runOn(const PlaneCurve& curve, float length, float spacing);

// The curve closed again by a disk of `radius` (plane_closing.h), its points
// about `spacing` apart on the arcs; arc lengths carried over from the curve.
PlaneCurve closedWith(const PlaneCurve& curve, float radius, float spacing);

} // namespace platefit
