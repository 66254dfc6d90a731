// Synthetic bone surfaces with known geometry, built in code for the tests of
// every room (surface, baseline, implant, CLI, render). Each mesh is welded,
// outward oriented (closed ones enclose positive volume), has vertex normals,
// and is in mm. Grids are regular with cells of `cellSize` mm, so a test can
// tell how far the facets may stray from the analytic shape.
#pragma once

#include "mesh/tri_mesh.h"

namespace platefit::test {

// Square in z = 0, centred at the origin, side `size`, normal +Z. Open.
TriMesh planeMesh(float size = 100.0f, float cellSize = 1.0f);

// The plane above with a square hole |x| < holeHalfWidth, |y| < holeHalfWidth
// cut out. holeHalfWidth and size/2 should be multiples of cellSize (the hole
// is made of whole cells). Open, with an inner boundary at the hole's rim.
TriMesh planeWithHoleMesh(float size = 100.0f, float holeHalfWidth = 5.0f, float cellSize = 1.0f);

// The plane above with a slot |x| < slotHalfWidth cut across it (two half
// planes; whole cells, so slotHalfWidth should be a multiple of cellSize). Open.
TriMesh slotPlaneMesh(float size = 100.0f, float slotHalfWidth = 1.5f, float cellSize = 0.5f);

// Icosphere centred at the origin; vertices on the sphere, facets inside it.
// At 6 subdivisions (81,920 triangles) of r = 50 no point of the mesh is more
// than 0.005 mm inside the sphere. Closed.
TriMesh sphereMesh(float radius = 50.0f, int subdivisions = 6);

// Capped cylinder centred at the origin along unit `axis`. The side has
// `segments` facets around (256 at r = 30: at most 0.0023 mm inside the
// circle) and rows of about 1 mm along the axis. Closed.
TriMesh cylinderMesh(glm::vec3 axis = {0.0f, 0.0f, 1.0f}, float radius = 30.0f, float length = 120.0f,
                     int segments = 256);

// Height field z = amplitude * sin(2 pi x / wavelength) over the square
// |x|, |y| <= size / 2, normal roughly +Z. Open.
TriMesh sineWaveMesh(float amplitude = 5.0f, float wavelength = 40.0f, float size = 100.0f,
                     float cellSize = 0.5f);

// A closed box with every face gridded (cells of about cellSize mm).
TriMesh gridBoxMesh(glm::vec3 lo, glm::vec3 hi, float cellSize = 1.0f);

// A thick slab with a convex 90 deg edge: the box x in [-60, 0], y in [-30, 30],
// z in [-40, 0]. The edge runs along Y at x = 0, z = 0 between the top face
// (z = 0, normal +Z) and the side face (x = 0, normal +X). Closed.
TriMesh boxEdgeMesh(float cellSize = 1.0f);

// A concave 90 deg corner: the floor z = 0 for x in [-60, 0] (normal +Z) meets
// the wall x = 0 for z in [0, 60] (normal -X); y in [-30, 30]. One open sheet.
TriMesh concaveCornerMesh(float cellSize = 1.0f);

// The plane z = 0 (|x|, |y| <= size / 2) with a straight groove along Y: walls
// x = -+width/2 down to the floor z = -depth. One open sheet, normal +Z on the
// plane, toward the groove's inside on its walls.
TriMesh grooveMesh(float width = 1.5f, float depth = 2.0f, float size = 100.0f, float cellSize = 0.5f);

// A bowl: the spherical cap z = radius - sqrt(radius^2 - x^2 - y^2) over
// |x|, |y| <= size / 2 (size / 2 under radius / sqrt 2), its floor at the
// origin, normal roughly +Z (toward the bowl's inside). Open.
TriMesh bowlMesh(float radius = 30.0f, float size = 40.0f, float cellSize = 0.5f);

// A thick slab with a gap through it and a far wall seen through the gap: two
// closed boxes x in [-size/2, -halfGap] and [halfGap, size/2], y in [-size/2,
// size/2], z in [-thickness, 0] (the front surface z = 0, normal +Z; the gap's
// walls x = -+halfGap), and the plane z = -farWall (normal +Z) behind them.
// halfGap and size/2 should be multiples of cellSize.
TriMesh gappedSlabMesh(float halfGap = 1.5f, float thickness = 10.0f, float farWall = 60.0f,
                       float size = 60.0f, float cellSize = 0.5f);

} // namespace platefit::test
