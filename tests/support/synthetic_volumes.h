// Analytic test volumes: a field of world position sampled at every voxel
// centre, with fields whose zero level is a known sphere.
#pragma once

#include <filesystem>
#include <functional>

#include <glm/glm.hpp>

#include "geometry/volume.h"

namespace platefit::test {

// Samples field(world position) at every voxel centre of the grid.
Volume sampleVolume(glm::ivec3 dims, glm::vec3 spacing, glm::vec3 origin, glm::mat3 direction,
                    const std::function<float(glm::vec3)>& field);

// Positive inside a ball, in mm: radius - distance from the centre.
std::function<float(glm::vec3)> ballField(glm::vec3 centre, float radius);
// Positive inside a shell between two radii.
std::function<float(glm::vec3)> shellField(glm::vec3 centre, float inner, float outer);

// A volume as INRIMAGE-4 floats with 1 mm voxels (the format keeps no origin).
void writeFloatInr(const std::filesystem::path& path, const Volume& volume);

} // namespace platefit::test
