// Fracture lines: the line a surgeon draws on the bone where it is broken. Its
// points snap to the bone, and the stretch between two points is traced on the
// surface by the baseline's walk (straight on across a gap, as a plate's path
// goes). A plate placed across a line sits on its nearest point, aimed
// perpendicular to it (fracture_plates.h).
//
// Sides: standing on the bone (head along its outward normal N) and looking
// along the line (from its first point toward its last, tangent T), left is
// N x T and right is T x N.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "planning/plate/baseline.h"

namespace platefit {

// An Alt+click this close to a line (mm, on the bone) places the plate across it.
inline constexpr float kFractureReachMm = 10.0f;
// The second plate of a pair lies this far along the line from the first (mm).
inline constexpr float kParallelOffsetMm = 10.0f;
// The line's tangent at a point is the chord from this far before it to this
// far after it (mm): one direction at a corner between two drawn stretches,
// and none of the walk's small steps.
inline constexpr float kTangentWindowMm = 1.0f;

// A point of a line: where it is, the bone's normal there, the line's unit
// tangent toward its last point, and the arc length from its first point.
struct LinePoint {
    glm::vec3 p{0.0f};
    glm::vec3 n{0.0f, 0.0f, 1.0f};
    glm::vec3 t{1.0f, 0.0f, 0.0f};
    float s = 0.0f;
};

struct FractureLine {
    std::vector<glm::vec3> points;     // the drawn points, snapped to the bone
    std::vector<BaselineSample> path;  // traced through them, ordered by s (from the first point)
    std::vector<float> pointS;         // arc length of each drawn point along the path
    std::vector<std::string> warnings; // stretches the walk could not trace, drawn straight

    float length() const { return path.empty() ? 0.0f : path.back().s; }
    // A line of one point (still being drawn) has no direction.
    bool hasDirection() const { return length() > 1e-3f; }
};

// Snaps the points to the bone (named "fracture point 2" in a message) and
// traces the stretches between them, crossing gaps up to maxSpan mm (the
// catalog's path limit). A stretch the walk cannot follow (over an edge, a gap
// wider than maxSpan) is drawn straight, with a warning. Fails when a point
// has no bone near it.
Expected<FractureLine> traceFracture(const Surface& surface, const std::vector<glm::vec3>& points,
                                     float maxSpan);

// The line at arc length s (clamped to its ends); its tangent is +X when it has no direction.
LinePoint lineAt(const FractureLine& line, float s);

// The line's point nearest q; empty when the line has no direction.
std::optional<LinePoint> nearestOnLine(const FractureLine& line, const glm::vec3& q);

// The direction that crosses the line at right angles on the bone: perpendicular
// to its tangent, in the bone's tangent plane, toward the line's left.
glm::vec3 acrossDirection(const LinePoint& at);

// Which side of the line q lies on, seen from `at` (q's nearest point): +1
// left, -1 right; and how far from the line, measured in the bone's tangent
// plane there (the height above the bone left out).
struct LineOffset {
    int side = 1;
    float distance = 0.0f;
};
LineOffset offsetFromLine(const LinePoint& at, const glm::vec3& q);

// Whether q lies within reach of the line (a line of one point: of that point).
bool withinReach(const FractureLine& line, const glm::vec3& q, float reach = kFractureReachMm);

// The index of the line nearest q among those within reach of it; empty when none is.
std::optional<std::size_t> lineWithinReach(const std::vector<FractureLine>& lines, const glm::vec3& q,
                                           float reach = kFractureReachMm);

} // namespace platefit
