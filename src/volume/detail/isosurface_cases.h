// The marching-cubes case table, derived at run time rather than typed in: for
// each of the 256 inside/outside patterns of a cell's corners, the surface's
// boundary is traced on the six faces (ambiguous faces always separate the inside
// corners, a rule that depends on the face alone, so neighbouring cells agree and
// the surface has no cracks), the pieces are chained into loops oriented with the
// outside (lower values) in front, and each loop is cut into triangles.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

namespace platefit {

// Cell corner c sits at offset (c & 1, (c >> 1) & 1, (c >> 2) & 1).
// Edge e runs along axis e / 4 from corner edgeCorners[e][0] to edgeCorners[e][1].
struct CellEdges {
    std::array<std::array<std::uint8_t, 2>, 12> corners;
};

// Vertex slots 0-11 are the cell's edges; 12 + l is the centre of loop l, used when
// no corner of the loop can see all others without crossing a face (such a fan
// diagonal could coincide with one in the neighbouring cell).
struct CellCase {
    std::vector<std::array<std::uint8_t, 3>> triangles;  // counter-clockwise seen from outside
    std::vector<std::vector<std::uint8_t>> centredLoops; // edges of loops that need a centre
};

class CaseTable {
public:
    CaseTable();

    const CellCase& operator[](int code) const { return m_cases[std::size_t(code)]; }
    const CellEdges& edges() const { return m_edges; }

private:
    CellEdges m_edges;
    std::array<CellCase, 256> m_cases;
};

} // namespace platefit
