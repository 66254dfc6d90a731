#include "support/synthetic_volumes.h"

#include <algorithm>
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
