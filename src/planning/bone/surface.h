// The bone surface as something to ask questions of: an Embree 3 BVH over the
// mesh for picking, ray casts and closest-point queries. Immutable once built,
// so any number of threads may query it at once. A mesh in pieces (a bone's
// fragments) may have a BVH per piece under one scene of instances, so that
// moving pieces builds no BVH: only a new scene of the pieces' placements.
#pragma once

#include <cstdint>
#include <limits>
#include <memory>
#include <optional>
#include <span>
#include <vector>

#include "core/expected.h"
#include "mesh/ray.h"
#include "mesh/tri_mesh.h"

namespace platefit {

struct SurfaceHit {
    glm::vec3 point{0.0f};
    glm::vec3 normal{0.0f, 0.0f, 1.0f}; // interpolated vertex normal, unit length
    std::uint32_t triangle = 0;
    float distance = 0.0f; // along the ray (in units of |direction|), or to the query point
};

class Surface {
public:
    // Builds the BVH; the mesh must have triangles (normals are computed if missing).
    static Expected<std::shared_ptr<const Surface>> build(std::shared_ptr<const TriMesh> mesh);

    // Builds a BVH for each piece of the mesh (pieces[i]: its triangles; every
    // triangle in one piece, no vertex in two), kept for every placement of
    // the pieces, and places piece i by placements[i]: a rigid motion (a
    // rotation, then a translation; glm's columns) from where the mesh has it.
    // The surface answers as build() of the mesh with its pieces so moved
    // would: mesh() is that mesh, its triangles numbered as in the given one.
    static Expected<std::shared_ptr<const Surface>> buildInPieces(std::shared_ptr<const TriMesh> mesh,
                                                                  std::vector<std::vector<std::uint32_t>> pieces,
                                                                  std::span<const glm::dmat4> placements);

    // The same pieces at new placements (one per piece, from where the mesh
    // given to buildInPieces has it): no BVH is built, only a scene of the
    // pieces' instances (tens of microseconds); the mesh is copied and the
    // pieces whose placement changed are moved in it (vertices and normals).
    // Fails for a surface built whole.
    Expected<std::shared_ptr<const Surface>> placed(std::span<const glm::dmat4> placements) const;

    // How many pieces it was built in (0: built whole), and whether other is
    // a placement of the same built pieces (their BVHs shared, not rebuilt).
    std::size_t pieceCount() const;
    bool sharesPiecesWith(const Surface& other) const;

    ~Surface();
    Surface(const Surface&) = delete;
    Surface& operator=(const Surface&) = delete;

    const TriMesh& mesh() const { return *m_mesh; }
    const std::shared_ptr<const TriMesh>& sharedMesh() const { return m_mesh; }
    const Box& bounds() const { return m_bounds; }

    // The first hit along the ray, with the interpolated normal.
    std::optional<SurfaceHit> pick(const Ray& ray) const;
    // pick of each ray: hits[i] for rays[i] (hits as long as rays). Rays cast
    // side by side (under a ring, under a plate) are traced sixteen at a time,
    // several times faster than one by one.
    void pickMany(std::span<const Ray> rays, std::span<std::optional<SurfaceHit>> hits) const;

    // The surface point nearest to p within maxDistance (mm).
    std::optional<SurfaceHit> closestPoint(const glm::vec3& p,
                                           float maxDistance = std::numeric_limits<float>::infinity()) const;

    // Every triangle with a point within radius (mm) of p, each once, in no
    // particular order (appended to `triangles`).
    void trianglesNear(const glm::vec3& p, float radius, std::vector<std::uint32_t>& triangles) const;

    // Unit geometric normal of a triangle.
    glm::vec3 faceNormal(std::uint32_t triangle) const;

    // Interpolated unit normal at barycentric (u, v) of a triangle.
    glm::vec3 interpolatedNormal(std::uint32_t triangle, float u, float v) const;

    struct Impl;

private:
    SurfaceHit hitOn(std::uint32_t triangle, float u, float v, float distance) const;
    explicit Surface(std::shared_ptr<const TriMesh> mesh, std::unique_ptr<Impl> impl);
    // The pieces of impl at its placements: its top scene, the mesh and the
    // bounds, those of the pieces previous has at the same place taken from it.
    static Expected<std::shared_ptr<const Surface>> placedPieces(std::unique_ptr<Impl> impl,
                                                                 const Surface* previous);

    std::shared_ptr<const TriMesh> m_mesh;
    std::unique_ptr<Impl> m_impl;
    Box m_bounds;
};

} // namespace platefit
