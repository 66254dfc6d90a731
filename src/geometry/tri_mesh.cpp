// TriMesh basics: bounds, normals and clean-up (welding: weld.cpp).
#include "geometry/tri_mesh.h"

#include <algorithm>
#include <cstdint>
#include <limits>

#include "geometry/page_prefault.h"

namespace platefit {

Box boundingBox(const TriMesh& mesh)
{
    Box box;
    box.min = glm::vec3(std::numeric_limits<float>::max());
    box.max = glm::vec3(std::numeric_limits<float>::lowest());
    bool any = false;
    auto include = [&](const glm::vec3& p) {
        box.min = glm::min(box.min, p);
        box.max = glm::max(box.max, p);
        any = true;
    };
    if (mesh.triangles.empty()) {
        std::for_each(mesh.positions.begin(), mesh.positions.end(), include);
        return any ? box : Box{};
    }
    // Only positions a triangle uses count. They are marked first (a byte per
    // position, small enough to stay in cache) and then read in order: reading
    // them through the triangles instead is a cache miss a corner on a large mesh.
    std::vector<std::uint8_t> used(mesh.positions.size(), 0);
    for (const glm::uvec3& t : mesh.triangles) {
        used[t.x] = used[t.y] = used[t.z] = 1;
    }
    for (std::size_t i = 0; i < mesh.positions.size(); ++i) {
        if (used[i]) {
            include(mesh.positions[i]);
        }
    }
    return any ? box : Box{};
}

glm::vec3 triangleAreaNormal(const TriMesh& mesh, std::size_t t)
{
    const glm::uvec3& tri = mesh.triangles[t];
    const glm::vec3& a = mesh.positions[tri.x];
    return glm::cross(mesh.positions[tri.y] - a, mesh.positions[tri.z] - a);
}

void computeVertexNormals(TriMesh& mesh)
{
    std::vector<glm::vec3> sum;
    reservePrefaulted(sum, mesh.positions.size());
    sum.assign(mesh.positions.size(), glm::vec3(0.0f));
    for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
        const glm::vec3 n = triangleAreaNormal(mesh, t);
        for (int k = 0; k < 3; ++k) {
            sum[mesh.triangles[t][k]] += n;
        }
    }
    for (glm::vec3& n : sum) {
        const float length = glm::length(n);
        n = length > 0.0f ? n / length : glm::vec3(0.0f, 0.0f, 1.0f);
    }
    mesh.normals = std::move(sum);
}

std::size_t removeDegenerateTriangles(TriMesh& mesh)
{
    const Box box = boundingBox(mesh);
    // Relative to the mesh's size so the test means the same in any unit.
    const float scale = std::max(box.diagonal(), 1e-30f);
    const float minDoubleArea = 1e-12f * scale * scale;
    std::size_t kept = 0;
    for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
        const glm::uvec3 tri = mesh.triangles[t];
        const bool repeats = tri.x == tri.y || tri.y == tri.z || tri.x == tri.z;
        if (!repeats && glm::length(triangleAreaNormal(mesh, t)) > minDoubleArea) {
            mesh.triangles[kept++] = tri;
        }
    }
    const std::size_t removed = mesh.triangles.size() - kept;
    mesh.triangles.resize(kept);
    return removed;
}

void appendMesh(TriMesh& a, const TriMesh& b)
{
    const auto offset = static_cast<std::uint32_t>(a.positions.size());
    const bool keepNormals = a.normals.size() == a.positions.size() && b.normals.size() == b.positions.size();
    a.positions.insert(a.positions.end(), b.positions.begin(), b.positions.end());
    if (keepNormals) {
        a.normals.insert(a.normals.end(), b.normals.begin(), b.normals.end());
    } else {
        a.normals.clear();
    }
    for (const glm::uvec3& t : b.triangles) {
        a.triangles.push_back(t + glm::uvec3(offset));
    }
}

void scaleMesh(TriMesh& mesh, float factor)
{
    for (glm::vec3& p : mesh.positions) {
        p *= factor;
    }
}

} // namespace platefit
