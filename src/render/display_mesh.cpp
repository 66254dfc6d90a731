// Preparing meshes for drawing with meshoptimizer (see display_mesh.h).
#include "render/display_mesh.h"

#include <cstdint>
#include <limits>
#include <vector>

#include <meshoptimizer.h>

#include "mesh/mesh_topology.h"

namespace platefit {

namespace {

static_assert(sizeof(glm::uvec3) == 3 * sizeof(unsigned int), "triangles are read as a flat index list");

const unsigned int* indices(const TriMesh& mesh) { return &mesh.triangles.front().x; }
std::size_t indexCount(const TriMesh& mesh) { return 3 * mesh.triangles.size(); }

// The triangles given as indices into mesh, with only the vertices they use.
TriMesh compacted(const TriMesh& mesh, const std::vector<unsigned int>& kept)
{
    constexpr std::uint32_t unused = std::numeric_limits<std::uint32_t>::max();
    std::vector<std::uint32_t> remap(mesh.positions.size(), unused);
    TriMesh out;
    out.triangles.reserve(kept.size() / 3);
    for (std::size_t i = 0; i + 2 < kept.size(); i += 3) {
        glm::uvec3 t;
        for (int k = 0; k < 3; ++k) {
            std::uint32_t& to = remap[kept[i + std::size_t(k)]];
            if (to == unused) {
                to = static_cast<std::uint32_t>(out.positions.size());
                out.positions.push_back(mesh.positions[kept[i + std::size_t(k)]]);
            }
            t[k] = to;
        }
        out.triangles.push_back(t);
    }
    return out;
}

} // namespace

void optimizeVertexCache(TriMesh& mesh)
{
    if (mesh.triangles.empty()) {
        return;
    }
    std::vector<unsigned int> ordered(indexCount(mesh));
    meshopt_optimizeVertexCache(ordered.data(), indices(mesh), ordered.size(), mesh.positions.size());
    for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
        mesh.triangles[t] = {ordered[3 * t], ordered[3 * t + 1], ordered[3 * t + 2]};
    }
}

Faces facesOf(const TriMesh& mesh)
{
    return checkShell(mesh).closedOutward() ? Faces::ClosedOutward : Faces::TwoSided;
}

TriMesh simplifiedProxy(const TriMesh& mesh, std::size_t maxTriangles)
{
    if (mesh.triangles.empty()) {
        return mesh;
    }
    const std::size_t target = 3 * maxTriangles;
    std::vector<unsigned int> kept(indexCount(mesh));
    // An error bound of 1% of the mesh's size: far below what a moving view shows.
    constexpr float targetError = 1e-2f;
    std::size_t count =
        meshopt_simplify(kept.data(), indices(mesh), kept.size(), &mesh.positions.front().x,
                         mesh.positions.size(), sizeof(glm::vec3), target, targetError, 0, nullptr);
    if (count > target) { // the edge collapse stopped at the error bound: cluster instead
        count = meshopt_simplifySloppy(kept.data(), indices(mesh), kept.size(), &mesh.positions.front().x,
                                       mesh.positions.size(), sizeof(glm::vec3), target, 1.0f, nullptr);
    }
    kept.resize(count);
    TriMesh proxy = compacted(mesh, kept);
    computeVertexNormals(proxy);
    optimizeVertexCache(proxy);
    return proxy;
}

BoneDisplay prepareBoneDisplay(const TriMesh& bone, std::size_t proxyTriangles)
{
    BoneDisplay display;
    display.faces = facesOf(bone);
    display.full = bone;
    optimizeVertexCache(display.full);
    if (bone.triangles.size() > proxyTriangles) {
        display.proxy = simplifiedProxy(bone, proxyTriangles);
        display.proxyFaces = facesOf(*display.proxy);
    }
    return display;
}

} // namespace platefit
