#include "planning/fragments/detail/surface_samples.h"

#include <algorithm>

namespace platefit::detail {

SurfaceSamples strideSamples(const TriMesh& mesh, std::size_t count)
{
    SurfaceSamples samples;
    const std::size_t vertices = mesh.positions.size();
    const std::size_t stride =
        std::max<std::size_t>(1, (vertices + count - 1) / std::max<std::size_t>(1, count));
    for (std::size_t v = 0; v < vertices; v += stride) {
        samples.points.emplace_back(mesh.positions[v]);
        samples.normals.emplace_back(mesh.normals[v]);
    }
    return samples;
}

} // namespace platefit::detail
