// The bone surface as something to ask questions of: an Embree 3 BVH over the
// mesh for picking, ray casts and closest-point queries. Immutable once built,
// so any number of threads may query it at once.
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

    std::shared_ptr<const TriMesh> m_mesh;
    std::unique_ptr<Impl> m_impl;
    Box m_bounds;
};

} // namespace platefit
