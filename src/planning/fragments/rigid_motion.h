// A rigid motion (a rotation, then a translation) in double precision: where a
// fragment is moved to, and what registration finds. Plans store it as a 4x4
// matrix, row-major, in mm.
#pragma once

#include <array>
#include <optional>
#include <string>

#include <glm/glm.hpp>

namespace platefit {

using Matrix4Rows = std::array<std::array<double, 4>, 4>;

struct RigidMotion {
    glm::dmat3 rotation{1.0};
    glm::dvec3 translation{0.0};

    glm::dvec3 apply(const glm::dvec3& p) const { return rotation * p + translation; }
    glm::vec3 apply(const glm::vec3& p) const { return glm::vec3(apply(glm::dvec3(p))); }
    glm::vec3 turn(const glm::vec3& v) const { return glm::vec3(rotation * glm::dvec3(v)); }
    bool isIdentity() const { return rotation == glm::dmat3(1.0) && translation == glm::dvec3(0.0); }
    bool operator==(const RigidMotion&) const = default;
};

// first, then second.
RigidMotion then(const RigidMotion& first, const RigidMotion& second);
RigidMotion inverse(const RigidMotion& motion);

// The rotation by `degrees` about the unit axis.
glm::dmat3 rotationAbout(const glm::dvec3& axis, double degrees);
// Turned about the x, then the y, then the z axis through `pivot` (degrees),
// then moved by `translation` (mm): what `reduce --move RX,RY,RZ,TX,TY,TZ` does
// to a fragment about its centre.
RigidMotion motionFromAngles(const glm::dvec3& degrees, const glm::dvec3& translation,
                             const glm::dvec3& pivot);

// The angle of the motion's rotation, degrees (0 to 180).
double rotationDegrees(const RigidMotion& motion);
// How far the motion moves a point (a fragment's centre), mm.
double shiftOf(const RigidMotion& motion, const glm::dvec3& point);

Matrix4Rows rowsOf(const RigidMotion& motion);
// The motion as glm's 4x4 matrix (columns), as a Surface places its pieces.
glm::dmat4 matrixOf(const RigidMotion& motion);
// The motion a 4x4 row-major matrix holds, or why it holds none: a rotation
// part that is not orthonormal with determinant +1 (within 1e-4), a last row
// that is not 0 0 0 1, or a translation beyond limits::kCoordinateMm.
std::optional<RigidMotion> motionOfRows(const Matrix4Rows& rows, std::string& problem);

} // namespace platefit
