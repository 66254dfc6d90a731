// Analytic test volumes: a field of world position sampled at every voxel
// centre, with fields whose zero level is a known sphere.
#pragma once

#include <filesystem>
#include <functional>

#include <glm/glm.hpp>

#include "volume/volume.h"

namespace platefit::test {

// Samples field(world position) at every voxel centre of the grid.
Volume sampleVolume(glm::ivec3 dims, glm::vec3 spacing, glm::vec3 origin, glm::mat3 direction,
                    const std::function<float(glm::vec3)>& field);

// Positive inside a ball, in mm: radius - distance from the centre.
std::function<float(glm::vec3)> ballField(glm::vec3 centre, float radius);
// Positive inside a shell between two radii.
std::function<float(glm::vec3)> shellField(glm::vec3 centre, float inner, float outer);

// An asymmetric head in LPS (mm): a ball with a bump on the patient's left (+x)
// and a smaller one anterior (-y), so that a mirrored, swapped or rotated reading
// of a file puts a bump where it does not belong. The bumps do not touch each
// other, so the surface is the ball's sphere and two caps joined along two circles.
struct Phantom {
    struct Ball {
        glm::vec3 centre;
        float radius;
    };
    Ball head{{31.0f, 30.0f, 29.0f}, 16.0f};
    Ball left{{47.0f, 30.0f, 29.0f}, 6.0f};     // reaches 22 mm to the left of the centre
    Ball anterior{{31.0f, 14.0f, 29.0f}, 4.0f}; // reaches 20 mm in front of it

    // Positive inside, in mm: the largest of radius - distance over the balls.
    float field(glm::vec3 p) const;
    // Exact distance from p to the surface (where field is 0).
    float distance(glm::vec3 p) const;
    // The outward unit normal of the surface nearest to p (of the ball that holds p deepest).
    glm::vec3 normal(glm::vec3 p) const;
};

// A volume as INRIMAGE-4 floats with 1 mm voxels (the format keeps no origin).
void writeFloatInr(const std::filesystem::path& path, const Volume& volume);

} // namespace platefit::test
