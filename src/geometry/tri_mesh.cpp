// TriMesh basics: bounds, normals, welding and clean-up.
#include "geometry/tri_mesh.h"

#include <algorithm>
#include <cstring>
#include <limits>
#include <unordered_map>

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
    } else {
        for (const glm::uvec3& t : mesh.triangles) {
            for (int k = 0; k < 3; ++k) {
                include(mesh.positions[t[k]]);
            }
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
    std::vector<glm::vec3> sum(mesh.positions.size(), glm::vec3(0.0f));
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

namespace {

struct PositionBits {
    std::uint32_t x, y, z;
    bool operator==(const PositionBits&) const = default;
};

struct PositionBitsHash {
    std::size_t operator()(const PositionBits& p) const
    {
        std::uint64_t h = 1469598103934665603ull;
        for (std::uint32_t v : {p.x, p.y, p.z}) {
            h = (h ^ v) * 1099511628211ull;
        }
        return static_cast<std::size_t>(h);
    }
};

PositionBits bitsOf(glm::vec3 p)
{
    // -0 and +0 are the same point.
    p += glm::vec3(0.0f);
    PositionBits bits;
    std::memcpy(&bits.x, &p.x, 4);
    std::memcpy(&bits.y, &p.y, 4);
    std::memcpy(&bits.z, &p.z, 4);
    return bits;
}

} // namespace

std::size_t weldIdenticalPositions(TriMesh& mesh)
{
    std::unordered_map<PositionBits, std::uint32_t, PositionBitsHash> index;
    index.reserve(mesh.positions.size());
    std::vector<glm::vec3> welded;
    welded.reserve(mesh.positions.size() / 4 + 16);
    std::vector<std::uint32_t> remap(mesh.positions.size(), std::numeric_limits<std::uint32_t>::max());
    for (glm::uvec3& tri : mesh.triangles) {
        for (int k = 0; k < 3; ++k) {
            std::uint32_t& target = remap[tri[k]];
            if (target == std::numeric_limits<std::uint32_t>::max()) {
                const glm::vec3 p = mesh.positions[tri[k]];
                auto [it, inserted] =
                    index.try_emplace(bitsOf(p), static_cast<std::uint32_t>(welded.size()));
                if (inserted) {
                    welded.push_back(p);
                }
                target = it->second;
            }
            tri[k] = target;
        }
    }
    const std::size_t removed = mesh.positions.size() - welded.size();
    mesh.positions = std::move(welded);
    mesh.normals.clear();
    return removed;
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
    const bool keepNormals = a.normals.size() == a.positions.size() &&
                             b.normals.size() == b.positions.size();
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
