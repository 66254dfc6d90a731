// Inside the isosurface: the slabs marching cubes runs in, one per thread, and
// how they are joined into one mesh (keeping only the largest piece when asked)
// with every slab's share done on its own thread.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/parallel_shares.h"
#include "mesh/tri_mesh.h"

namespace platefit {

inline constexpr std::uint32_t noVertex = 0xffffffffu;

// Edge vertex ids of one slice of grid points, indexed like the padded masks.
struct SliceCache {
    std::vector<std::uint32_t> x, y;
    std::uint32_t validFrom = 0;

    void keepOnlyValid()
    {
        for (std::vector<std::uint32_t>* v : {&x, &y}) {
            for (std::uint32_t& id : *v) {
                id = id >= validFrom ? id : noVertex;
            }
        }
        validFrom = 0;
    }
};

// A slab's own mesh, and its first and last slices (the first is the previous
// slab's last). A slab holds at least four layers of cells, so the vertices it
// shares with the previous slab were all made before any of its last slice.
struct Slab {
    TriMesh mesh;
    SliceCache first, last;
};

// Room for the output without regrowing, in huge pages (see adviseHugePages).
void reserveMesh(TriMesh& mesh, std::size_t triangles, std::size_t vertices);

struct JoinedSurface {
    TriMesh mesh;
    std::size_t trianglesExtracted = 0;
    std::size_t pieces = 0; // connected pieces before any were dropped (0: not counted)
};

// The slabs as one mesh (the slabs are emptied).
JoinedSurface joinSlabs(std::vector<Slab>& slabs, bool keepLargestPiece);

} // namespace platefit
