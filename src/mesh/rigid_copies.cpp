// Rigid copies of a part in a mesh: found by the part's triangles at an index
// offset, confirmed by the positions (a frame of three of the part's points
// carried to the copy's, every point checked).
#include "mesh/rigid_copies.h"

namespace platefit {

namespace {

// Three points of the part far apart (the first, the farthest from it, the
// farthest from the line through both): a frame that rounding hardly turns.
struct Anchors {
    std::uint32_t a = 0, b = 0, c = 0;
};

Anchors anchorsOf(const std::vector<glm::vec3>& points)
{
    Anchors anchors;
    float far = 0.0f;
    for (std::uint32_t v = 0; v < points.size(); ++v) {
        if (const float d = glm::distance(points[v], points[0]); d > far) {
            far = d;
            anchors.b = v;
        }
    }
    const glm::vec3 axis = glm::normalize(points[anchors.b] - points[0]);
    far = 0.0f;
    for (std::uint32_t v = 0; v < points.size(); ++v) {
        const glm::vec3 off = points[v] - points[0];
        if (const float d = glm::length(off - glm::dot(off, axis) * axis); d > far) {
            far = d;
            anchors.c = v;
        }
    }
    return anchors;
}

// The orthonormal frame of three points (columns), right-handed.
glm::mat3 frameOf(const glm::vec3& a, const glm::vec3& b, const glm::vec3& c)
{
    const glm::vec3 x = glm::normalize(b - a);
    const glm::vec3 z = glm::normalize(glm::cross(x, c - a));
    return glm::mat3(x, glm::cross(z, x), z);
}

bool sameTriangles(const TriMesh& mesh, std::uint32_t first, const TriMesh& part, std::uint32_t offset)
{
    for (std::size_t k = 0; k < part.triangles.size(); ++k) {
        if (mesh.triangles[first + k] != part.triangles[k] + glm::uvec3(offset)) {
            return false;
        }
    }
    return true;
}

bool samePositions(const TriMesh& mesh, const TriMesh& part, std::uint32_t offset, const Anchors& anchors,
                   float tolerance)
{
    const std::vector<glm::vec3>& from = part.positions;
    const auto at = [&](std::uint32_t v) { return mesh.positions[offset + v]; };
    const glm::mat3 rotation = frameOf(at(anchors.a), at(anchors.b), at(anchors.c)) *
                               glm::transpose(frameOf(from[anchors.a], from[anchors.b], from[anchors.c]));
    for (std::uint32_t v = 0; v < from.size(); ++v) {
        const glm::vec3 moved = at(anchors.a) + rotation * (from[v] - from[anchors.a]);
        if (!(glm::distance(moved, at(v)) <= tolerance)) {
            return false;
        }
    }
    return true;
}

} // namespace

std::vector<TriangleRun> findRigidCopies(const TriMesh& mesh, const std::vector<const TriMesh*>& parts,
                                         float tolerance)
{
    std::vector<TriangleRun> copies;
    std::vector<Anchors> anchors;
    for (const TriMesh* part : parts) {
        anchors.push_back(part->positions.size() >= 3 ? anchorsOf(part->positions) : Anchors{});
    }
    for (std::uint32_t t = 0; t < mesh.triangles.size();) {
        const glm::uvec3 tri = mesh.triangles[t];
        std::uint32_t step = 1;
        for (std::size_t k = 0; k < parts.size() && step == 1; ++k) {
            const TriMesh& part = *parts[k];
            const auto count = static_cast<std::uint32_t>(part.triangles.size());
            if (count == 0 || part.positions.size() < 3 || mesh.triangles.size() - t < count) {
                continue;
            }
            // The offset that makes the part's first triangle this one.
            const glm::uvec3 head = part.triangles[0];
            const std::uint32_t offset = tri.x - head.x;
            const bool fits = tri.x >= head.x && tri == head + glm::uvec3(offset) &&
                              std::size_t(offset) + part.positions.size() <= mesh.positions.size();
            if (fits && sameTriangles(mesh, t, part, offset) &&
                samePositions(mesh, part, offset, anchors[k], tolerance)) {
                copies.push_back({t, count});
                step = count;
            }
        }
        t += step;
    }
    return copies;
}

} // namespace platefit
