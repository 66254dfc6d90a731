// The baseline: the polyline on the bone along which a plate lies, sampled every
// `accuracy` mm, each sample with its surface normal and signed arc length from
// the centre (negative toward -D, positive toward +D). Where the bone has a gap
// (a fracture, a hole) the path runs straight across it: a span.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "planning/bone/outer_pick.h"
#include "planning/bone/surface.h"

namespace platefit {

enum class BaselineMethod { Walk, Cascade };

const char* methodName(BaselineMethod method); // "walk" / "cascade"
std::optional<BaselineMethod> parseMethod(const std::string& name);

// Where a plate sits: a surface point, its normal and the plate's axis in the
// tangent plane (unit, perpendicular to normal).
struct Placement {
    glm::vec3 centre{0.0f};
    glm::vec3 normal{0.0f, 0.0f, 1.0f};
    glm::vec3 direction{1.0f, 0.0f, 0.0f};
};

// A baseline point the user dragged: the sample at arc length s now passes
// through position (a point on the surface). The walk traces the surface from
// the centre through each marker and on along the last tangent; s stays the
// true arc length, so the marker's sample gets the traced length to it and the
// samples between markers are evenly spaced (close to accuracy). The cascade
// ignores markers.
struct EditedMarker {
    float s = 0.0f;
    glm::vec3 position{0.0f};
};

struct BaselineRequest {
    Placement placement;
    float halfLength = 0.0f; // arc length to cover on each side of the middle, mm
    float accuracy = 1.0f;   // sample spacing, mm
    BaselineMethod method = BaselineMethod::Walk;
    std::vector<EditedMarker> markers;
    // Arc length from the centre to the middle of the stretch to cover (a plate
    // slid along its path): the baseline covers shift +- halfLength.
    float shift = 0.0f;
    // The widest gap the path crosses, mm; 0 ends the path at the first gap.
    float maxSpan = 0.0f;
    // The plate's smallest bend radius, mm: with it the baseline also holds the
    // plate's centreline (the path closed by a circle of this radius) and covers
    // shift +- halfLength along that centreline; 0: neither.
    float closingRadius = 0.0f;
    // Half the plate's width, mm: the centreline is closed over the bone's
    // rise within it beside the path (bone_envelope.h); 0: over the path alone.
    float closingHalfWidth = 0.0f;
};

struct BaselineSample {
    glm::vec3 p{0.0f};
    glm::vec3 n{0.0f, 0.0f, 1.0f};
    float s = 0.0f;
};

// A stretch of the path over no bone: it left the surface at fromS and met it
// again at toS (fromS < toS, both signed arc lengths).
struct Span {
    float fromS = 0.0f;
    float toS = 0.0f;

    float middle() const { return 0.5f * (fromS + toS); }
    float width() const { return toS - fromS; }
    bool contains(float s) const { return s > fromS && s < toS; }
};

// A point of the plate's centreline: the bone path closed by a rolling circle
// (see plate_centreline.h). It follows convex bone, lies across grooves, gaps
// and concave corners the circle cannot enter, and is where the plate's
// underside runs.
struct CentrelinePoint {
    glm::vec3 p{0.0f};
    glm::vec3 n{0.0f, 0.0f, 1.0f}; // unit, away from the bone, perpendicular to t
    glm::vec3 t{1.0f, 0.0f, 0.0f}; // unit, toward +s
    float sigma = 0.0f;            // arc length along the centreline; 0 over s = 0
    float s = 0.0f;                // arc length of the bone path under it
    bool onPath = true;            // on the bone path itself (false: lifted across a groove or corner)
};

// Where the surface gave out (a hole, the edge of the mesh, a grazing ray).
struct SurfaceEnd {
    int side = 1;          // +1 toward +D, -1 toward -D
    float distance = 0.0f; // arc length from the centre, mm
};

struct Baseline {
    std::vector<BaselineSample> samples;     // ordered by s, always contains s = 0
    std::vector<BaselineSample> trace;       // the fine path the samples were taken from, ordered by s
    std::vector<Span> spans;                 // ordered by s
    std::vector<CentrelinePoint> centreline; // empty unless the request gave a closing radius
    float shift = 0.0f;                      // the middle of the stretch it covers (the request's)
    std::optional<SurfaceEnd> end;           // set when the surface ended before halfLength
    std::string problem;                     // human message, empty when complete:
                                             // "surface ends 8.4 mm from the centre toward +D"

    bool complete() const { return problem.empty(); }
};

// Angle convention: 0 deg is normalize(N x Z) (X when N is parallel to Z); the
// angle turns counter-clockwise about N (90 deg is N x D0). angleOfDirection
// returns degrees in [0, 360).
glm::vec3 directionFromAngle(const glm::vec3& normal, float degrees);
float angleOfDirection(const glm::vec3& normal, const glm::vec3& direction);

// The old direction re-projected onto a new tangent plane (moving a plate keeps its aim).
glm::vec3 reprojectDirection(const glm::vec3& direction, const glm::vec3& newNormal);

// Snaps a point to the outer surface (snapToOuterSurface: the nearest surface
// point, or in a gap its outer level, looked for gapReach mm around); keeps
// `direction` re-projected onto the new tangent plane. Fails when the surface
// has no point near enough.
Expected<Placement> placeOnSurface(const Surface& surface, const glm::vec3& point, const glm::vec3& direction,
                                   float gapReach = kDefaultGapReachMm);

} // namespace platefit
