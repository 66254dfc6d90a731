// Checks of an extracted surface against the analytic sphere it came from.
#pragma once

#include <vector>

#include "mesh/tri_mesh.h"

namespace platefit::test {

// Largest distance of a vertex from the nearest of the spheres (centre, radii).
float worstSphereDistance(const TriMesh& mesh, glm::vec3 centre, const std::vector<float>& radii);

// Fraction of vertices whose normal points away from (+1) or toward (-1) the centre
// within 25 degrees, as sign says.
float radialNormalFraction(const TriMesh& mesh, glm::vec3 centre, float sign);

double ballVolume(float radius);

} // namespace platefit::test
