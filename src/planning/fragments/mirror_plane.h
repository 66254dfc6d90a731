// The bone's mid-sagittal plane, the mirror that maps its healthy side onto the
// broken one. Found by mirroring the bone across a first guess (the sagittal
// plane through its centre), registering the mirror image to the bone by ICP,
// and taking the plane of the registered mirror; or given by a point and a normal.
#pragma once

#include <cstddef>
#include <string>

#include <glm/glm.hpp>

#include "core/expected.h"
#include "mesh/tri_mesh.h"
#include "planning/bone/surface.h"

namespace platefit {

struct MirrorPlane {
    glm::dvec3 point{0.0};
    glm::dvec3 normal{1.0, 0.0, 0.0}; // unit

    glm::dvec3 mirrored(const glm::dvec3& p) const { return p - 2.0 * glm::dot(p - point, normal) * normal; }
    glm::vec3 mirrored(const glm::vec3& p) const { return glm::vec3(mirrored(glm::dvec3(p))); }
    glm::dvec3 mirroredDirection(const glm::dvec3& v) const { return v - 2.0 * glm::dot(v, normal) * normal; }
};

// The plane through `point` with normal `normal`, or why there is none (a
// normal of no length, a coordinate beyond limits::kCoordinateMm). The normal
// is made unit and turned toward +x, the patient's left.
Expected<MirrorPlane> mirrorPlaneThrough(const glm::dvec3& point, const glm::dvec3& normal);

// The mesh mirrored across the plane, its triangles turned so it stays outward.
TriMesh mirroredMesh(const TriMesh& mesh, const MirrorPlane& plane);

struct MirrorPlaneFit {
    MirrorPlane plane;
    double rmsMm = 0.0;      // of the registered mirror image to the bone (the pairs kept)
    int iterations = 0;      // of the registration
    std::size_t samples = 0; // points of the bone registered
};

// The plane of the bone's mirror symmetry, from the sagittal plane through its
// (area-weighted) centre; its normal toward +x. Fails when the bone has no
// surface to register or the registration finds too few pairs.
Expected<MirrorPlaneFit> findMirrorPlane(const Surface& bone);

} // namespace platefit
