// Points to register: a mesh's vertices, evenly strided down to a count, each
// with its vertex normal.
#pragma once

#include <cstddef>
#include <vector>

#include <glm/glm.hpp>

#include "mesh/tri_mesh.h"

namespace platefit::detail {

struct SurfaceSamples {
    std::vector<glm::dvec3> points;
    std::vector<glm::dvec3> normals; // unit
};

// At most `count` of the mesh's vertices (every k-th), with their normals; the
// mesh must have its vertex normals.
SurfaceSamples strideSamples(const TriMesh& mesh, std::size_t count);

} // namespace platefit::detail
