#include "planning/fragments/mirror_plane.h"

#include <cmath>

#include <Eigen/Eigenvalues>

#include "core/limits.h"
#include "planning/fragments/detail/surface_icp.h"
#include "planning/fragments/detail/surface_samples.h"
#include "planning/fragments/fragments.h"

namespace platefit {

namespace {

// Points of the bone registered to find its plane: enough to hold a skull's
// shape, few enough for the 0.5 s the plane may take.
constexpr std::size_t kPlaneSamples = 3000;

// The plane of a reflection x -> A x + b (A = I - 2 n n^T, b = 2 d n for the
// plane n.x = d), taken from a registered mirror that is nearly one: n the
// eigenvector of (I - A) / 2's largest eigenvalue, d = n.b / 2; through the
// point of the plane nearest `near`.
MirrorPlane planeOfReflection(const glm::dmat3& a, const glm::dvec3& b, const glm::dvec3& near)
{
    Eigen::Matrix3d half;
    for (int row = 0; row < 3; ++row) {
        for (int column = 0; column < 3; ++column) {
            const double sym = 0.5 * (a[column][row] + a[row][column]); // glm is column-major
            half(row, column) = 0.5 * ((row == column ? 1.0 : 0.0) - sym);
        }
    }
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(half);
    const Eigen::Vector3d largest = solver.eigenvectors().col(2); // eigenvalues ascend
    glm::dvec3 n(largest.x(), largest.y(), largest.z());
    n = glm::normalize(n.x < 0.0 ? -n : n);
    const double d = glm::dot(n, b) / 2.0;
    return {near - (glm::dot(n, near) - d) * n, n};
}

} // namespace

Expected<MirrorPlane> mirrorPlaneThrough(const glm::dvec3& point, const glm::dvec3& normal)
{
    for (int k = 0; k < 3; ++k) {
        if (Status inRange = limits::checkRange("the mirror plane's point", point[k], limits::kCoordinateMm);
            !inRange) {
            return fail(inRange.error());
        }
    }
    const double length = glm::length(normal);
    if (!std::isfinite(length) || length < 1e-9) {
        return fail("the mirror plane's normal has no length (or its three points lie on one line)");
    }
    const glm::dvec3 unit = normal / length;
    return MirrorPlane{point, unit.x < 0.0 ? -unit : unit};
}

TriMesh mirroredMesh(const TriMesh& mesh, const MirrorPlane& plane)
{
    TriMesh mirror;
    mirror.positions.reserve(mesh.positions.size());
    for (const glm::vec3& p : mesh.positions) {
        mirror.positions.push_back(plane.mirrored(p));
    }
    for (const glm::vec3& n : mesh.normals) {
        mirror.normals.emplace_back(plane.mirroredDirection(glm::dvec3(n)));
    }
    mirror.triangles.reserve(mesh.triangles.size());
    for (const glm::uvec3& t : mesh.triangles) {
        mirror.triangles.emplace_back(t.x, t.z, t.y); // a mirror turns the winding
    }
    return mirror;
}

Expected<MirrorPlaneFit> findMirrorPlane(const Surface& bone)
{
    const TriMesh& mesh = bone.mesh();
    if (mesh.triangles.empty()) {
        return fail("the bone has no surface to find its mirror plane on");
    }
    const glm::dvec3 centre = surfaceCentre(findFragments(mesh));
    const MirrorPlane guess{centre, {1.0, 0.0, 0.0}};
    detail::SurfaceSamples samples = detail::strideSamples(mesh, kPlaneSamples);
    for (std::size_t i = 0; i < samples.points.size(); ++i) {
        samples.points[i] = guess.mirrored(samples.points[i]);
        samples.normals[i] = guess.mirroredDirection(samples.normals[i]);
    }
    const detail::IcpResult fit = detail::registerToSurface(samples.points, samples.normals, bone, {});
    if (fit.pairs < samples.points.size() / 4) {
        return fail("the bone's mirror image did not register onto it (" + std::to_string(fit.pairs) +
                    " of " + std::to_string(samples.points.size()) +
                    " points paired): it is not near symmetric about a sagittal plane");
    }
    // The mirror then the registration: x -> R (H x + 2 (n0.c) n0) + t, H = I - 2 n0 n0^T.
    const glm::dvec3 n0 = guess.normal;
    const glm::dmat3 h = glm::dmat3(1.0) - 2.0 * glm::outerProduct(n0, n0);
    const glm::dmat3 a = fit.motion.rotation * h;
    const glm::dvec3 b = fit.motion.rotation * (2.0 * glm::dot(n0, centre) * n0) + fit.motion.translation;
    return MirrorPlaneFit{planeOfReflection(a, b, centre), fit.rmsMm, fit.iterations, samples.points.size()};
}

} // namespace platefit
