// Internals of the baseline (not for other rooms): each side of the centre is
// traced into a fine polyline on the surface (by walking or by the cascade of
// rays), which is then resampled by arc length into the baseline's samples.
#pragma once

#include <string>
#include <vector>

#include "planning/plate/baseline.h"

namespace platefit::baseline_detail {

// A point of a traced side; s is the arc length from the centre (>= 0).
struct PathPoint {
    glm::vec3 p{0.0f};
    glm::vec3 n{0.0f, 0.0f, 1.0f};
    float s = 0.0f;
    bool knot = false; // must become a sample exactly: the centre and edited markers
};

struct SideRequest {
    Placement placement; // direction already unit and tangent
    int side = 1;        // +1 traces along +D, -1 along -D
    float halfLength = 0.0f;
    float accuracy = 1.0f;
    std::vector<EditedMarker> markers; // this side's only, nearest the centre first
    float maxSpan = 0.0f;
};

struct SidePath {
    std::vector<PathPoint> points; // points[0] is the centre
    std::vector<Span> spans;       // gaps crossed, in this side's arc length (s >= 0)
    std::string problem;           // why tracing stopped early; empty when it did not
};

// A loop's count from a ratio of lengths, at most limits::kMaxTraceSteps (0 for
// NaN or a negative ratio): no product of it overflows an int.
int boundedCount(double ratio);

// Arc length a side must reach so that samples `accuracy` apart beyond the
// last knot (at lastKnot) cover halfLength.
float coveringLength(float lastKnot, float halfLength, float accuracy);

// "surface ends 8.4 mm from the centre toward +D", with an optional reason appended.
std::string endMessage(const std::string& what, float distance, int side, const std::string& why = {});

SidePath walkSide(const Surface& surface, const SideRequest& request);
SidePath cascadeSide(const Surface& surface, const SideRequest& request);

// The side's samples beyond the centre, ordered outward (s > 0): evenly spaced
// between knots and `accuracy` apart after the last up to the covering length,
// ending with the point where tracing stopped early, if any.
std::vector<BaselineSample> resampleSide(const SidePath& path, float accuracy, float halfLength);

} // namespace platefit::baseline_detail
