#include "planning/fragments/detail/surface_icp.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include <Eigen/Dense>

#include "core/parallel_shares.h"

namespace platefit::detail {

namespace {

// A point as moved so far, paired with the closest point of the surface.
struct Pair {
    glm::dvec3 moved{0.0};
    glm::dvec3 onSurface{0.0};
    glm::dvec3 normal{0.0}; // the surface's, unit
    double distance = 0.0;
    bool found = false;
};

// Normals further apart than this (60 degrees) pair a point with the wrong
// side of the surface: a thin bone's other face, a gap's wall.
constexpr double kMinNormalAgreement = 0.5;

void pairUp(std::span<const glm::dvec3> points, std::span<const glm::dvec3> normals, const Surface& surface,
            const RigidMotion& motion, float reach, std::vector<Pair>& pairs)
{
    const std::size_t shares = sharesFor(points.size(), 256);
    runShares(shares, [&](std::size_t share) {
        const std::size_t last = shareStart(points.size(), share + 1, shares);
        for (std::size_t i = shareStart(points.size(), share, shares); i < last; ++i) {
            Pair& pair = pairs[i];
            pair.moved = motion.apply(points[i]);
            const auto hit = surface.closestPoint(glm::vec3(pair.moved), reach);
            pair.found =
                hit && glm::dot(motion.rotation * normals[i], glm::dvec3(hit->normal)) >= kMinNormalAgreement;
            if (pair.found) {
                pair.onSurface = glm::dvec3(hit->point);
                pair.normal = glm::dvec3(hit->normal);
                pair.distance = glm::length(pair.onSurface - pair.moved);
            }
        }
    });
}

// The pairs kept: those found, the farthest `trimmed` share of them left out.
std::vector<const Pair*> keptPairs(const std::vector<Pair>& pairs, double trimmed)
{
    std::vector<const Pair*> kept;
    for (const Pair& pair : pairs) {
        if (pair.found) {
            kept.push_back(&pair);
        }
    }
    const auto keep = static_cast<std::size_t>(std::ceil(double(kept.size()) * (1.0 - trimmed)));
    if (keep < kept.size()) {
        std::nth_element(kept.begin(), kept.begin() + std::ptrdiff_t(keep), kept.end(),
                         [](const Pair* a, const Pair* b) { return a->distance < b->distance; });
        kept.resize(keep);
    }
    return kept;
}

// The small motion (a turn about `centre`, then a shift) that best closes the
// kept pairs' distances along the surface's normals, linearised in the turn;
// nothing when the pairs do not fix it (all on one plane, say).
std::optional<RigidMotion> closingStep(const std::vector<const Pair*>& kept, const glm::dvec3& centre)
{
    Eigen::Matrix<double, 6, 6> normal = Eigen::Matrix<double, 6, 6>::Zero();
    Eigen::Matrix<double, 6, 1> right = Eigen::Matrix<double, 6, 1>::Zero();
    for (const Pair* pair : kept) {
        const glm::dvec3 turn = glm::cross(pair->moved - centre, pair->normal);
        Eigen::Matrix<double, 6, 1> row;
        row << turn.x, turn.y, turn.z, pair->normal.x, pair->normal.y, pair->normal.z;
        const double gap = glm::dot(pair->onSurface - pair->moved, pair->normal);
        normal += row * row.transpose();
        right += row * gap;
    }
    const Eigen::LDLT<Eigen::Matrix<double, 6, 6>> solver(normal);
    if (solver.info() != Eigen::Success || !solver.isPositive()) {
        return std::nullopt;
    }
    const Eigen::Matrix<double, 6, 1> x = solver.solve(right);
    if (!x.allFinite()) {
        return std::nullopt;
    }
    const glm::dvec3 omega(x[0], x[1], x[2]), shift(x[3], x[4], x[5]);
    const double radians = glm::length(omega);
    const glm::dmat3 turn =
        radians > 0.0 ? rotationAbout(omega / radians, radians * 180.0 / std::numbers::pi) : glm::dmat3(1.0);
    return RigidMotion{turn, centre - turn * centre + shift};
}

} // namespace

IcpResult registerToSurface(std::span<const glm::dvec3> points, std::span<const glm::dvec3> normals,
                            const Surface& surface, const RigidMotion& start, const IcpOptions& options)
{
    IcpResult result;
    result.motion = start;
    std::vector<Pair> pairs(points.size());
    for (result.iterations = 1; result.iterations <= options.maxIterations; ++result.iterations) {
        pairUp(points, normals, surface, result.motion, options.pairReachMm, pairs);
        const std::vector<const Pair*> kept = keptPairs(pairs, options.trimmed);
        result.pairs = kept.size();
        if (kept.size() < 6) {
            break;
        }
        glm::dvec3 centre(0.0);
        double squares = 0.0;
        for (const Pair* pair : kept) {
            centre += pair->moved;
            squares += pair->distance * pair->distance;
        }
        centre /= double(kept.size());
        result.rmsMm = std::sqrt(squares / double(kept.size()));
        const std::optional<RigidMotion> step = closingStep(kept, centre);
        if (!step) {
            break;
        }
        result.motion = then(result.motion, *step);
        double farthest = 0.0;
        for (const Pair* pair : kept) {
            farthest = std::max(farthest, glm::length(step->apply(pair->moved) - pair->moved));
        }
        if (farthest < options.convergedMm) {
            break;
        }
    }
    result.iterations = std::min(result.iterations, options.maxIterations);
    return result;
}

} // namespace platefit::detail
