// Whether a mesh is a closed, consistently oriented 2-manifold shell, and its
// volume: the checks a printable plate and an extracted bone surface must pass.
#pragma once

#include <cstddef>
#include <cstdint>

#include "mesh/tri_mesh.h"

namespace platefit {

struct ShellCheck {
    std::size_t edges = 0;
    std::size_t boundaryEdges = 0;    // in one triangle only
    std::size_t nonManifoldEdges = 0; // in three or more triangles
    std::size_t misorientedEdges = 0; // two triangles walking the edge the same way
    std::size_t components = 0;       // connected through shared edges
    long eulerCharacteristic = 0;     // V - E + F over used vertices
    double volume = 0.0;              // signed, mm^3; positive when outward oriented
    // Where to look: the vertices of the first edge that is not in exactly two
    // triangles walked opposite ways (both 0 when every edge is), and a triangle
    // of another piece than the first triangle's (0 when there is one piece).
    std::uint32_t badEdgeFrom = 0, badEdgeTo = 0;
    std::uint32_t strayTriangle = 0;

    // Every edge in exactly two triangles, walked in opposite directions.
    bool closedManifold() const
    {
        return boundaryEdges == 0 && nonManifoldEdges == 0 && misorientedEdges == 0;
    }
    // Closed, consistent and enclosing positive volume.
    bool closedOutward() const { return closedManifold() && volume > 0.0; }
};

ShellCheck checkShell(const TriMesh& mesh);

// Signed volume by the divergence theorem (exact for closed meshes).
double signedVolume(const TriMesh& mesh);

} // namespace platefit
