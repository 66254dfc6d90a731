// A fragment the scan did not separate (a crack that did not go through, noisy
// CT) is split along a fracture line: the bone is cut by the surface swept from
// the line through the bone along its normals.
// - A line that lies in a plane along its normals (a fracture across a bone's
//   body, traced between two points) is cut by that plane, on the loops of it
//   that are the line's (detail/plane_cut.h): they are closed, so such a cut
//   always goes all the way round.
// - Any other line (or one whose plane has no loop of its own) sweeps a ribbon
//   of triangles: from each point of the line (in even stretches of 2 mm at
//   most, whatever steps it was traced in) a segment from a little above the
//   bone down to its far side (where a ray along -normal leaves the bone, plus
//   a little), going on a little past the line's ends so that a line drawn to
//   the bone's edge cuts through it.
// Every triangle the cut passes through is split where it does, and the two
// sides get their own copies of the new vertices: they no longer share one,
// so they are fragments of their own (fragments.h). A cut that does not go
// all the way round (a line that stops short of the bone's edge) is taken back
// whole. The cut is not capped: the pieces are open there, which planning on
// their outer surface does not mind.
#pragma once

#include <span>
#include <vector>

#include "core/expected.h"
#include "planning/bone/bone.h"

namespace platefit {

// A line on the bone, as traced on its surface: its points in order, and the
// bone's outward unit normal at each.
struct CutLine {
    std::vector<glm::vec3> points;
    std::vector<glm::vec3> normals;
};

// How far the ribbon reaches above the bone and past the line's ends (mm).
inline constexpr float kCutOverhangMm = 3.0f;
// The line is swept in even stretches of at most this (mm).
inline constexpr float kCutStretchMm = 2.0f;
// How far along -normal the far side of the bone is looked for (from a point
// on an edge of the bone, the ray runs along it), and how deep the ribbon
// reaches when none is found there (an open mesh, mm).
inline constexpr float kCutFarSideMm = 100.0f;
inline constexpr float kCutMaxDepthMm = 30.0f;

// The mesh of surface cut along each line (in order). Triangles keep their
// orientation; the cut's new vertices get normals interpolated along their
// edges. Fails for a line of fewer than two distinct points or with a normal
// missing.
Expected<TriMesh> cutAlongLines(const Surface& surface, std::span<const CutLine> lines);

// The bone cut along the lines: the same source and hash (it is still the
// scan), its mesh cut and its BVH built again. No lines: the bone itself.
Expected<Bone> cutBone(const Bone& bone, std::span<const CutLine> lines);

} // namespace platefit
