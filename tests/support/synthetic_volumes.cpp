#include "support/synthetic_volumes.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <string>

#include "support/test_files.h"

namespace platefit::test {

Volume sampleVolume(glm::ivec3 dims, glm::vec3 spacing, glm::vec3 origin, glm::mat3 direction,
                    const std::function<float(glm::vec3)>& field)
{
    Volume v;
    v.dims = dims;
    v.spacing = spacing;
    v.origin = origin;
    v.direction = direction;
    v.values.resize(v.voxelCount());
    std::size_t n = 0;
    for (int k = 0; k < dims.z; ++k) {
        for (int j = 0; j < dims.y; ++j) {
            for (int i = 0; i < dims.x; ++i) {
                v.values[n++] = field(v.toWorld(glm::vec3(i, j, k)));
            }
        }
    }
    return v;
}

std::function<float(glm::vec3)> ballField(glm::vec3 centre, float radius)
{
    return [=](glm::vec3 p) { return radius - glm::distance(p, centre); };
}

std::function<float(glm::vec3)> shellField(glm::vec3 centre, float inner, float outer)
{
    return [=](glm::vec3 p) {
        const float d = glm::distance(p, centre);
        return std::min(outer - d, d - inner);
    };
}

namespace {

float depth(const Phantom::Ball& b, glm::vec3 p) { return b.radius - glm::distance(p, b.centre); }

// Distance from p to the circle where the spheres of a and b meet.
float distanceToSeam(const Phantom::Ball& a, const Phantom::Ball& b, glm::vec3 p)
{
    const glm::vec3 axis = glm::normalize(b.centre - a.centre);
    const float d = glm::distance(a.centre, b.centre);
    const float along = (d * d + a.radius * a.radius - b.radius * b.radius) / (2.0f * d);
    const glm::vec3 centre = a.centre + along * axis;
    const float radius = std::sqrt(a.radius * a.radius - along * along);
    const glm::vec3 offset = p - centre;
    const float height = glm::dot(offset, axis);
    const float across = glm::length(offset - height * axis);
    return std::hypot(height, across - radius);
}

} // namespace

float Phantom::field(glm::vec3 p) const
{
    return std::max({depth(head, p), depth(left, p), depth(anterior, p)});
}

// The surface is made of the part of each sphere outside the other balls, bounded
// by the two seams. The nearest point of a sphere to p is p's radial projection
// onto it, and sphere points get farther from p with their angle from it; so the
// nearest surface point is a projection that lies outside the other balls, or
// else on a seam.
float Phantom::distance(glm::vec3 p) const
{
    const std::array<const Ball*, 3> balls{&head, &left, &anterior};
    float best = std::min(distanceToSeam(head, left, p), distanceToSeam(head, anterior, p));
    for (const Ball* b : balls) {
        const glm::vec3 radial = p - b->centre;
        if (glm::length(radial) < 1e-6f) {
            continue;
        }
        const glm::vec3 q = b->centre + b->radius * glm::normalize(radial);
        bool onSurface = true;
        for (const Ball* other : balls) {
            onSurface = onSurface && (other == b || depth(*other, q) <= 1e-4f);
        }
        if (onSurface) {
            best = std::min(best, std::fabs(depth(*b, p)));
        }
    }
    return best;
}

glm::vec3 Phantom::normal(glm::vec3 p) const
{
    const Ball* deepest = &head;
    for (const Ball* b : {&left, &anterior}) {
        deepest = depth(*b, p) > depth(*deepest, p) ? b : deepest;
    }
    return glm::normalize(p - deepest->centre);
}

// A CT volume as INRIMAGE-4 floats: a 256-byte header, then the voxels.
void writeFloatInr(const std::filesystem::path& path, const Volume& volume)
{
    std::string header = "#INRIMAGE-4#{\nXDIM=" + std::to_string(volume.dims.x) +
                         "\nYDIM=" + std::to_string(volume.dims.y) +
                         "\nZDIM=" + std::to_string(volume.dims.z) +
                         "\nVDIM=1\nTYPE=float\nPIXSIZE=32 bits\nCPU=decm\nVX=1\nVY=1\nVZ=1\n";
    header.append(256 - header.size() - 4, '\n');
    header += "##}\n";
    std::string bytes(reinterpret_cast<const char*>(volume.values.data()),
                      volume.values.size() * sizeof(float));
    test::writeBytes(path, header + bytes);
}

} // namespace platefit::test
