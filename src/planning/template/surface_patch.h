// A piece of the bone surface being cut into a template's top: its vertices
// (with their normals) each carry one value, the distance to the plates'
// footprints, and the patch is cut along the lines where that value reaches a
// level, the way marching squares cuts a grid: the region's edge at the
// margin, the seat's rim around the footprint.
#pragma once

#include <functional>
#include <vector>

#include "mesh/tri_mesh.h"

namespace platefit {

struct SurfacePatch {
    TriMesh mesh;              // positions, unit normals, triangles (outward, as the bone's)
    std::vector<float> values; // one per position

    bool empty() const { return mesh.triangles.empty(); }
};

// The value of a point of the patch (its distance to the footprints).
using PatchValue = std::function<float(const glm::vec3&)>;

// Splits every triangle that level crosses along it: each edge crossed gets
// one new vertex, shared by the triangles on both sides, on the edge where
// valueAt reaches level (found by bisection, so the cut is where the value
// is, not where a straight line between the corners' values puts it); its
// normal is interpolated. A value within a hair of level is moved just above
// it first, so no cut lands on a corner and no sliver of zero area is made.
void splitAtLevel(SurfacePatch& patch, float level, const PatchValue& valueAt);

// Keeps the triangles whose corners all lie at or below level (after
// splitAtLevel, every triangle lies on one side) and drops the vertices no
// triangle uses any more.
void keepBelow(SurfacePatch& patch, float level);

// Keeps the triangles with a corner above level: after splitAtLevel, those
// on the other side from keepBelow's.
void keepAbove(SurfacePatch& patch, float level);

// Whether a point of the patch is to be kept whichever way the bone faces there.
using PatchPin = std::function<bool(const glm::vec3&)>;

// Keeps the triangles that face up (the cosine of the angle between their
// normal and unit up at least minCosine) and those whose corners are all
// pinned, whichever way they face.
void keepFacing(SurfacePatch& patch, const glm::vec3& up, float minCosine, const PatchPin& pinned);

// The patch's triangles whose corners are all pinned, over all its positions.
TriMesh pinnedPart(const TriMesh& mesh, const PatchPin& pinned);

// Drops the triangles around every corner where the patch's outline touches
// itself (a corner with two runs of outline through it), again until there
// is none, then keeps the largest piece; returns how many corners there were.
std::size_t openPinches(SurfacePatch& patch);

// Keeps only the largest piece (by area) of those connected through shared
// vertices; returns how many other pieces were dropped.
std::size_t keepLargestPiece(SurfacePatch& patch);

} // namespace platefit
