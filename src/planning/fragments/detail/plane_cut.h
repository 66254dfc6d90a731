// A line that lies in a plane (a fracture across a bone's body, traced as the
// bone's section between two points) is cut by that plane: the plane meets a
// closed surface in closed loops, so the cut always goes all the way round,
// where a ribbon swept along the normals folds over itself where they turn (at
// a ridge or a border). Only the loops the line runs along are cut: a loop
// comes within kOnLineMm of it, every point of the loop facing the way the
// line's bone faces is within the overhang of the line (the line goes across
// the bone's near side, to its edges), and the loop's far side is within the
// bone's depth under the line. Any other loop of the plane is left whole.
#pragma once

#include <optional>
#include <span>

#include "planning/fragments/bone_cut.h"
#include "planning/fragments/detail/edge_cuts.h"

namespace platefit {

// A loop counts as the line's when it comes this close to it (mm).
inline constexpr float kOnLineMm = 1.5f;
// A line is planar when none of its points is farther than this from the plane fitted to it (mm).
inline constexpr float kPlanarLineMm = 1.5f;

struct CutPlane {
    glm::vec3 point{0.0f};
    glm::vec3 normal{0.0f, 0.0f, 1.0f}; // unit
};

// The plane of the line: fitted to its points when it bends (by more than
// kPlanarLineMm), else through it along its bone's mean normal; none when the
// line leaves it by more than kPlanarLineMm or its normals are, on the whole,
// more across it than along it.
std::optional<CutPlane> planeOfLine(const CutLine& line);

// The edges of mesh the plane passes through, on the loops that are the
// line's (see above); depthMm: how deep the bone is under the line, the
// overhang included. Empty when no loop is the line's.
EdgeCuts planeCuts(const TriMesh& mesh, const CutPlane& plane, const CutLine& line, float depthMm);

// Takes back the loops of a cut that never come within kOnLineMm of the line
// (where a ribbon folds deep in the bone it may close a small loop of its own,
// which would make a sliver of a fragment).
void keepLoopsAlongLine(const TriMesh& mesh, EdgeCuts& cuts, const CutLine& line);

} // namespace platefit
