#include "planning/fragments/rigid_motion.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/limits.h"

namespace platefit {

RigidMotion then(const RigidMotion& first, const RigidMotion& second)
{
    return {second.rotation * first.rotation, second.rotation * first.translation + second.translation};
}

RigidMotion inverse(const RigidMotion& motion)
{
    const glm::dmat3 back = glm::transpose(motion.rotation);
    return {back, -(back * motion.translation)};
}

glm::dmat3 rotationAbout(const glm::dvec3& axis, double degrees)
{
    const double a = degrees * std::numbers::pi / 180.0, c = std::cos(a), s = std::sin(a);
    const glm::dvec3 u = glm::normalize(axis);
    // Rodrigues: c I + s [u]x + (1 - c) u u^T, column by column.
    glm::dmat3 r(c);
    const glm::dmat3 cross(glm::dvec3(0.0, u.z, -u.y), glm::dvec3(-u.z, 0.0, u.x),
                           glm::dvec3(u.y, -u.x, 0.0));
    return r + s * cross + (1.0 - c) * glm::outerProduct(u, u);
}

RigidMotion motionFromAngles(const glm::dvec3& degrees, const glm::dvec3& translation,
                             const glm::dvec3& pivot)
{
    const glm::dmat3 rotation = rotationAbout({0.0, 0.0, 1.0}, degrees.z) *
                                rotationAbout({0.0, 1.0, 0.0}, degrees.y) *
                                rotationAbout({1.0, 0.0, 0.0}, degrees.x);
    return {rotation, pivot - rotation * pivot + translation};
}

double rotationDegrees(const RigidMotion& motion)
{
    const glm::dmat3& r = motion.rotation;
    const double cosine = std::clamp((r[0][0] + r[1][1] + r[2][2] - 1.0) / 2.0, -1.0, 1.0);
    return std::acos(cosine) * 180.0 / std::numbers::pi;
}

double shiftOf(const RigidMotion& motion, const glm::dvec3& point)
{
    return glm::length(motion.apply(point) - point);
}

glm::dmat4 matrixOf(const RigidMotion& motion)
{
    glm::dmat4 matrix(motion.rotation);
    matrix[3] = glm::dvec4(motion.translation, 1.0);
    return matrix;
}

Matrix4Rows rowsOf(const RigidMotion& motion)
{
    Matrix4Rows rows{};
    for (int row = 0; row < 3; ++row) {
        for (int column = 0; column < 3; ++column) {
            rows[row][column] = motion.rotation[column][row]; // glm is column-major
        }
        rows[row][3] = motion.translation[row];
    }
    rows[3] = {0.0, 0.0, 0.0, 1.0};
    return rows;
}

std::optional<RigidMotion> motionOfRows(const Matrix4Rows& rows, std::string& problem)
{
    constexpr double tolerance = 1e-4;
    for (const auto& row : rows) {
        if (!std::all_of(row.begin(), row.end(), [](double v) { return std::isfinite(v); })) {
            problem = "a value is not a finite number";
            return std::nullopt;
        }
    }
    if (rows[3] != std::array<double, 4>{0.0, 0.0, 0.0, 1.0}) {
        problem = "the last row is not 0 0 0 1";
        return std::nullopt;
    }
    RigidMotion motion;
    for (int row = 0; row < 3; ++row) {
        for (int column = 0; column < 3; ++column) {
            motion.rotation[column][row] = rows[row][column];
        }
        motion.translation[row] = rows[row][3];
        if (const Status inRange = limits::checkRange("its translation", rows[row][3], limits::kCoordinateMm);
            !inRange) {
            problem = inRange.error();
            return std::nullopt;
        }
    }
    const glm::dmat3 gram = glm::transpose(motion.rotation) * motion.rotation;
    for (int i = 0; i < 3; ++i) {
        for (int j = 0; j < 3; ++j) {
            if (std::abs(gram[i][j] - (i == j ? 1.0 : 0.0)) > tolerance) {
                problem = "its 3x3 part is not a rotation (not orthonormal)";
                return std::nullopt;
            }
        }
    }
    if (glm::determinant(motion.rotation) < 0.0) {
        problem = "its 3x3 part is a mirror image, not a rotation";
        return std::nullopt;
    }
    return motion;
}

} // namespace platefit
