// The mesh's edges a cut passes through, and the mesh split along them: each
// cut triangle split in three, each side of the cut with its own copies of the
// new vertices, so the two sides share none (bone_cut.h).
#pragma once

#include <cstdint>
#include <unordered_map>
#include <vector>

#include "mesh/tri_mesh.h"

namespace platefit {

// The key of the edge between two vertices, whichever way round.
std::uint64_t edgeKey(std::uint32_t a, std::uint32_t b);

// Where the cut passes through an edge: the point, at `share` of the way from
// its lower-numbered end; `cut` false once the cut is taken back.
struct EdgeCut {
    float share = 0.0f;
    bool cut = true;
    std::uint32_t lowCopy = 0;  // the new vertex on the side of the lower-numbered end
    std::uint32_t highCopy = 0; // and on the higher one's
};

using EdgeCuts = std::unordered_map<std::uint64_t, EdgeCut>;

// Where the cut passes through the edge with that key.
glm::vec3 cutPoint(const TriMesh& mesh, std::uint64_t key, const EdgeCut& cut);

// A cut edge of a loop, and a triangle of the mesh it is an edge of.
struct LoopEdge {
    std::uint64_t key = 0;
    std::uint32_t triangle = 0;
};

// The cuts (those still cut) in loops: two cut edges of one triangle are of
// the same loop. A loop round a closed surface is closed; one that ends is
// taken back by keepSplittableCuts.
std::vector<std::vector<LoopEdge>> cutLoops(const TriMesh& mesh, const EdgeCuts& cuts);

// A triangle is split in two along a cut through two of its edges. Where the
// cut ends inside a triangle (one edge cut, or three where it folds through),
// its cuts are taken back, and so on until every triangle has two or none: a
// cut that does not go all the way round is no cut at all.
void keepSplittableCuts(const TriMesh& mesh, EdgeCuts& cuts);

// The mesh split along the cuts kept: their new vertices appended (two copies
// each, normals interpolated along the edge), the cut triangles split, each
// turning as it did.
void splitAlongCuts(TriMesh& mesh, EdgeCuts& cuts);

} // namespace platefit
