// The cut of a planar line by its plane, on the loops that are the line's
// (see plane_cut.h).
#include "planning/fragments/detail/plane_cut.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace platefit {

namespace {

// Normals further across the plane than this (the cosine of 60 degrees) are not along it.
constexpr float kAlongPlane = 0.5f;
// A point of the loop faces the way the line's bone does within 60 degrees.
constexpr float kFacingLine = 0.5f;

float distanceToLine(const CutLine& line, const glm::vec3& p)
{
    float nearest = std::numeric_limits<float>::infinity();
    for (std::size_t i = 0; i + 1 < line.points.size(); ++i) {
        const glm::vec3 a = line.points[i], ab = line.points[i + 1] - a;
        const float squared = glm::dot(ab, ab);
        const float t = squared > 0.0f ? std::clamp(glm::dot(p - a, ab) / squared, 0.0f, 1.0f) : 0.0f;
        nearest = std::min(nearest, glm::length(a + t * ab - p));
    }
    return nearest;
}

} // namespace

std::optional<CutPlane> planeOfLine(const CutLine& line)
{
    glm::dvec3 centre(0.0);
    for (const glm::vec3& p : line.points) {
        centre += glm::dvec3(p);
    }
    centre /= double(line.points.size());
    Eigen::Matrix3d spread = Eigen::Matrix3d::Zero();
    for (const glm::vec3& p : line.points) {
        const Eigen::Vector3d d(p.x - centre.x, p.y - centre.y, p.z - centre.z);
        spread += d * d.transpose();
    }
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(spread / double(line.points.size()));
    const auto direction = [&](int k) {
        const Eigen::Vector3d v = solver.eigenvectors().col(k); // eigenvalues ascend
        return glm::vec3(float(v.x()), float(v.y()), float(v.z()));
    };
    glm::vec3 facing(0.0f);
    for (const glm::vec3& n : line.normals) {
        facing += n;
    }
    // A line that bends well beyond the tolerance lies in the plane of its
    // bend; a straighter one in the plane through it along its bone's normal.
    const bool bends = std::sqrt(solver.eigenvalues()(1)) > double(kPlanarLineMm);
    const glm::vec3 normal = bends ? direction(0) : glm::cross(direction(2), unitOrUp(facing));
    if (glm::length(normal) < 1e-3f) {
        return std::nullopt; // a straight line along its own normal: no plane
    }
    const CutPlane plane{glm::vec3(centre), glm::normalize(normal)};
    float across = 0.0f;
    for (std::size_t i = 0; i < line.points.size(); ++i) {
        if (std::abs(glm::dot(line.points[i] - plane.point, plane.normal)) > kPlanarLineMm) {
            return std::nullopt;
        }
        across += std::abs(glm::dot(line.normals[i], plane.normal));
    }
    // The normals along the plane on the whole (a real bone's turn this way and that).
    if (across > kAlongPlane * float(line.points.size())) {
        return std::nullopt;
    }
    return plane;
}

EdgeCuts planeCuts(const TriMesh& mesh, const CutPlane& plane, const CutLine& line, float depthMm)
{
    // A vertex on the plane counts as in front of it, so every edge crosses it or not.
    constexpr float kOnPlane = 1e-6f;
    std::vector<float> side(mesh.positions.size());
    for (std::size_t v = 0; v < side.size(); ++v) {
        const float s = glm::dot(mesh.positions[v] - plane.point, plane.normal);
        side[v] = std::abs(s) < kOnPlane ? kOnPlane : s;
    }
    EdgeCuts cuts;
    for (const glm::uvec3& tri : mesh.triangles) {
        for (int k = 0; k < 3; ++k) {
            const std::uint32_t low = std::min(tri[k], tri[(k + 1) % 3]), high = std::max(tri[k], tri[(k + 1) % 3]);
            if ((side[low] > 0.0f) != (side[high] > 0.0f)) {
                cuts.emplace(edgeKey(low, high), EdgeCut{side[low] / (side[low] - side[high])});
            }
        }
    }
    glm::vec3 lineFacing(0.0f);
    for (const glm::vec3& n : line.normals) {
        lineFacing += n;
    }
    lineFacing = unitOrUp(lineFacing);
    for (const std::vector<LoopEdge>& loop : cutLoops(mesh, cuts)) {
        bool near = false, outside = false;
        for (const LoopEdge& edge : loop) {
            const float distance = distanceToLine(line, cutPoint(mesh, edge.key, cuts.at(edge.key)));
            const bool facesLine = glm::dot(unitOrUp(triangleAreaNormal(mesh, edge.triangle)), lineFacing) > kFacingLine;
            near = near || distance <= kOnLineMm;
            outside = outside || distance > depthMm || (facesLine && distance > kCutOverhangMm);
        }
        if (!near || outside) {
            for (const LoopEdge& edge : loop) {
                cuts.erase(edge.key);
            }
        }
    }
    return cuts;
}

void keepLoopsAlongLine(const TriMesh& mesh, EdgeCuts& cuts, const CutLine& line)
{
    for (const std::vector<LoopEdge>& loop : cutLoops(mesh, cuts)) {
        const bool near = std::any_of(loop.begin(), loop.end(), [&](const LoopEdge& edge) {
            return distanceToLine(line, cutPoint(mesh, edge.key, cuts.at(edge.key))) <= kOnLineMm;
        });
        for (const LoopEdge& edge : loop) {
            cuts.at(edge.key).cut = cuts.at(edge.key).cut && near;
        }
    }
}

} // namespace platefit
