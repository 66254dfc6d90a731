// The bone surface of a CT volume: marching cubes at a threshold. Vertices on a
// cell edge are shared by the cells around it, so the mesh is welded and has no
// cracks; voxels outside the volume count as below the threshold, so the surface
// is closed even where bone touches the border. Triangles face outward (toward
// lower values) and vertex normals come from the volume's gradient.
#pragma once

#include <cstddef>

#include "core/progress.h"
#include "mesh/tri_mesh.h"
#include "volume/volume.h"

namespace platefit {

struct IsosurfaceOptions {
    float iso = 0.0f;             // voxels with value >= iso are inside
    int step = 1;                 // use every step-th voxel along each axis (1: full resolution)
    bool keepLargestPiece = true; // drop everything but the piece with the most triangles
    int threads = 0;              // 0: one per hardware thread
    Progress* progress = nullptr; // told "isosurface" and the share of layers done; may cancel
};

struct Isosurface {
    TriMesh mesh;
    std::size_t trianglesExtracted = 0; // before pieces were dropped
    std::size_t pieces = 0;             // connected pieces found before any were dropped (0: not counted)
    std::size_t piecesDropped = 0;
    bool cancelled = false; // progress asked to stop: the mesh is empty
};

Isosurface extractIsosurface(const Volume& volume, const IsosurfaceOptions& options);

} // namespace platefit
