// Meshes prepared for drawing, on any thread (no GL here): triangles in
// vertex-cache order (meshoptimizer), which faces can be seen, and for a large
// bone a proxy of at most proxyTriangleLimit triangles that the view draws
// while it moves. Picking and planning always use the full bone.
#pragma once

#include <cstddef>
#include <optional>

#include "mesh/tri_mesh.h"
#include "render/gpu_mesh.h"

namespace platefit {

inline constexpr std::size_t proxyTriangleLimit = 150000;

// Reorders the triangles for the GPU's vertex cache; the vertices stay as they are.
void optimizeVertexCache(TriMesh& mesh);

// ClosedOutward when the mesh is one or more closed, outward-oriented shells.
Faces facesOf(const TriMesh& mesh);

// A simplified copy of at most maxTriangles triangles that keeps the shape
// (meshoptimizer's edge collapse; its grid clustering when that cannot get so
// low), with only the vertices it uses, their normals, in vertex-cache order.
TriMesh simplifiedProxy(const TriMesh& mesh, std::size_t maxTriangles);

struct BoneDisplay {
    TriMesh full; // the bone's vertices, its triangles in vertex-cache order
    Faces faces = Faces::TwoSided;
    std::optional<TriMesh> proxy;       // none when the bone has proxyTriangles or fewer
    Faces proxyFaces = Faces::TwoSided; // simplification can open a shell: checked again
};

BoneDisplay prepareBoneDisplay(const TriMesh& bone, std::size_t proxyTriangles = proxyTriangleLimit);

} // namespace platefit
