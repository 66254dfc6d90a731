#include "support/test_meshes.h"

#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

namespace platefit::test {

TriMesh randomSoup(std::size_t count)
{
    std::mt19937 random(42);
    std::uniform_real_distribution<float> mantissa(-1.0f, 1.0f);
    std::uniform_int_distribution<int> exponent(-8, 8);
    TriMesh mesh;
    for (std::size_t t = 0; t < count; ++t) {
        for (int k = 0; k < 3; ++k) {
            mesh.positions.push_back({std::ldexp(mantissa(random), exponent(random)),
                                      std::ldexp(mantissa(random), exponent(random)),
                                      std::ldexp(mantissa(random), exponent(random))});
        }
        const auto base = static_cast<unsigned>(3 * t);
        mesh.triangles.push_back({base, base + 1, base + 2});
    }
    return mesh;
}

TriMesh joinedMesh(const TriMesh& a, const TriMesh& b)
{
    TriMesh both = a;
    const auto offset = std::uint32_t(a.positions.size());
    both.positions.insert(both.positions.end(), b.positions.begin(), b.positions.end());
    for (const glm::uvec3& t : b.triangles) {
        both.triangles.push_back(t + offset);
    }
    computeVertexNormals(both);
    return both;
}

TriMesh boxMesh(glm::vec3 lo, glm::vec3 hi)
{
    TriMesh mesh;
    for (int i = 0; i < 8; ++i) {
        mesh.positions.push_back({(i & 1) ? hi.x : lo.x, (i & 2) ? hi.y : lo.y, (i & 4) ? hi.z : lo.z});
    }
    // Each face as a quad (a, b, c, d) counter-clockwise seen from outside.
    const unsigned faces[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                                  {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
    for (const auto& f : faces) {
        mesh.triangles.push_back({f[0], f[1], f[2]});
        mesh.triangles.push_back({f[0], f[2], f[3]});
    }
    return mesh;
}

std::size_t normalsNotAreaWeighted(const TriMesh& mesh)
{
    REQUIRE(mesh.normals.size() == mesh.positions.size());
    std::vector<glm::dvec3> sums(mesh.positions.size(), glm::dvec3(0.0));
    for (const glm::uvec3& t : mesh.triangles) {
        const glm::dvec3 a(mesh.positions[t.x]), b(mesh.positions[t.y]), c(mesh.positions[t.z]);
        for (int k = 0; k < 3; ++k) {
            sums[t[k]] += glm::cross(b - a, c - a);
        }
    }
    std::size_t wrong = 0;
    for (std::size_t v = 0; v < sums.size(); ++v) {
        const double length = glm::length(sums[v]);
        const glm::vec3 expected = length > 0.0 ? glm::vec3(sums[v] / length) : glm::vec3(0.0f, 0.0f, 1.0f);
        wrong += !(glm::distance(mesh.normals[v], expected) <= 1e-5f);
    }
    return wrong;
}

float smallestDoubleArea(const TriMesh& mesh)
{
    float smallest = std::numeric_limits<float>::infinity();
    for (const glm::uvec3& t : mesh.triangles) {
        const glm::vec3 a = mesh.positions[t.x], b = mesh.positions[t.y], c = mesh.positions[t.z];
        smallest = std::min(smallest, glm::length(glm::cross(b - a, c - a)));
    }
    return smallest;
}

} // namespace platefit::test
