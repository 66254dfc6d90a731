// TriMesh basics: bounds, normals, welding and clean-up.
#include "geometry/tri_mesh.h"

#include <algorithm>
#include <bit>
#include <cstring>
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

namespace {

struct PositionBits {
    std::uint32_t x, y, z;
    bool operator==(const PositionBits&) const = default;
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

// The distinct positions of a mesh in order of first insertion, found through an
// open-addressing table (linear probing, power-of-two size, at most half full).
// std::unordered_map allocated a node per vertex and took most of the weld's time.
class PositionSet {
public:
    explicit PositionSet(std::size_t expected)
    {
        reservePrefaulted(m_positions, expected);
        resizeTable(std::bit_ceil(std::max<std::size_t>(2 * expected, 64)));
    }

    // The index of p, added if it is new.
    std::uint32_t insert(const glm::vec3& p)
    {
        if (2 * (m_positions.size() + 1) > m_slots.size()) {
            resizeTable(2 * m_slots.size());
        }
        const PositionBits bits = bitsOf(p);
        for (std::size_t slot = slotOf(bits);; slot = (slot + 1) & m_mask) {
            const std::uint32_t entry = m_slots[slot];
            if (entry == kEmpty) {
                const auto index = static_cast<std::uint32_t>(m_positions.size());
                m_slots[slot] = index;
                m_positions.push_back(p);
                return index;
            }
            if (bitsOf(m_positions[entry]) == bits) {
                return entry;
            }
        }
    }

    std::vector<glm::vec3> release() { return std::move(m_positions); }

private:
    static constexpr std::uint32_t kEmpty = std::numeric_limits<std::uint32_t>::max();

    std::size_t slotOf(const PositionBits& bits) const
    {
        // Mix all 96 bits; the top bits of the product index the table.
        std::uint64_t h = (std::uint64_t{bits.x} | std::uint64_t{bits.y} << 32) * 0x9E3779B97F4A7C15ull;
        h ^= (h >> 29) ^ (std::uint64_t{bits.z} * 0xC2B2AE3D27D4EB4Full);
        h *= 0x165667B19E3779F9ull;
        return static_cast<std::size_t>(h >> m_shift);
    }

    void resizeTable(std::size_t size)
    {
        m_slots.clear();
        reservePrefaulted(m_slots, size);
        m_slots.assign(size, kEmpty);
        m_mask = size - 1;
        m_shift = 64 - std::countr_zero(size);
        for (std::uint32_t index = 0; index < m_positions.size(); ++index) {
            std::size_t slot = slotOf(bitsOf(m_positions[index]));
            while (m_slots[slot] != kEmpty) {
                slot = (slot + 1) & m_mask;
            }
            m_slots[slot] = index;
        }
    }

    std::vector<glm::vec3> m_positions;
    std::vector<std::uint32_t> m_slots;
    std::size_t m_mask = 0;
    int m_shift = 0;
};

} // namespace

std::size_t weldIdenticalPositions(TriMesh& mesh)
{
    // An STL soup repeats each vertex about six times (three per triangle, six
    // triangles a vertex); the table grows if there are more distinct positions.
    PositionSet welded(mesh.positions.size() / 4 + 16);
    constexpr std::uint32_t kUnmapped = std::numeric_limits<std::uint32_t>::max();
    std::vector<std::uint32_t> remap;
    reservePrefaulted(remap, mesh.positions.size());
    remap.assign(mesh.positions.size(), kUnmapped);
    for (glm::uvec3& tri : mesh.triangles) {
        for (int k = 0; k < 3; ++k) {
            std::uint32_t& target = remap[tri[k]];
            if (target == kUnmapped) {
                target = welded.insert(mesh.positions[tri[k]]);
            }
            tri[k] = target;
        }
    }
    std::vector<glm::vec3> positions = welded.release();
    const std::size_t removed = mesh.positions.size() - positions.size();
    mesh.positions = std::move(positions);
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
