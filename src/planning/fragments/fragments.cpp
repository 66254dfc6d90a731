#include "planning/fragments/fragments.h"

#include <algorithm>
#include <unordered_map>

#include "mesh/disjoint_sets.h"

namespace platefit {

std::vector<Fragment> findFragments(const TriMesh& mesh)
{
    DisjointSets pieces(mesh.positions.size());
    for (const glm::uvec3& t : mesh.triangles) {
        pieces.unite(t.x, t.y);
        pieces.unite(t.x, t.z);
    }
    std::vector<Fragment> fragments;
    std::unordered_map<std::uint32_t, std::size_t> fragmentOfRoot;
    for (std::uint32_t t = 0; t < mesh.triangles.size(); ++t) {
        const glm::uvec3& tri = mesh.triangles[t];
        const auto [slot, added] = fragmentOfRoot.try_emplace(pieces.find(tri.x), fragments.size());
        if (added) {
            fragments.emplace_back();
        }
        Fragment& fragment = fragments[slot->second];
        fragment.triangles.push_back(t);
        const glm::vec3 &a = mesh.positions[tri.x], &b = mesh.positions[tri.y], &c = mesh.positions[tri.z];
        const glm::dvec3 da(a), db(b), dc(c);
        const double area = 0.5 * glm::length(glm::cross(db - da, dc - da));
        fragment.area += area;
        fragment.centre += area * (da + db + dc) / 3.0;
        fragment.volume += glm::dot(da, glm::cross(db, dc)) / 6.0;
        fragment.box.include(a);
        fragment.box.include(b);
        fragment.box.include(c);
    }
    for (Fragment& fragment : fragments) {
        fragment.centre =
            fragment.area > 0.0 ? fragment.centre / fragment.area : glm::dvec3(fragment.box.centre());
    }
    // Pieces were added in the order of their first triangle: a stable sort by size keeps it among equals.
    std::stable_sort(fragments.begin(), fragments.end(), [](const Fragment& a, const Fragment& b) {
        return a.triangles.size() > b.triangles.size();
    });
    return fragments;
}

glm::dvec3 surfaceCentre(const std::vector<Fragment>& fragments)
{
    glm::dvec3 sum(0.0);
    double area = 0.0;
    for (const Fragment& fragment : fragments) {
        sum += fragment.area * fragment.centre;
        area += fragment.area;
    }
    return area > 0.0 ? sum / area : glm::dvec3(0.0);
}

TriMesh fragmentMesh(const TriMesh& mesh, const Fragment& fragment)
{
    TriMesh piece;
    std::unordered_map<std::uint32_t, std::uint32_t> vertexOf;
    const bool withNormals = mesh.normals.size() == mesh.positions.size();
    piece.triangles.reserve(fragment.triangles.size());
    for (const std::uint32_t t : fragment.triangles) {
        glm::uvec3 tri = mesh.triangles[t];
        for (int k = 0; k < 3; ++k) {
            const auto [slot, added] = vertexOf.try_emplace(tri[k], std::uint32_t(piece.positions.size()));
            if (added) {
                piece.positions.push_back(mesh.positions[tri[k]]);
                if (withNormals) {
                    piece.normals.push_back(mesh.normals[tri[k]]);
                }
            }
            tri[k] = slot->second;
        }
        piece.triangles.push_back(tri);
    }
    return piece;
}

int fragmentOfTriangle(const std::vector<Fragment>& fragments, std::uint32_t triangle)
{
    for (std::size_t i = 0; i < fragments.size(); ++i) {
        if (std::binary_search(fragments[i].triangles.begin(), fragments[i].triangles.end(), triangle)) {
            return int(i);
        }
    }
    return -1;
}

std::vector<std::uint32_t> fragmentNumbers(const std::vector<Fragment>& fragments, std::size_t triangleCount)
{
    if (fragments.size() < 2) {
        return {};
    }
    std::vector<std::uint32_t> numbers(triangleCount, 0);
    for (std::size_t i = 0; i < fragments.size(); ++i) {
        for (const std::uint32_t triangle : fragments[i].triangles) {
            if (triangle < triangleCount) {
                numbers[triangle] = std::uint32_t(i + 1);
            }
        }
    }
    return numbers;
}

} // namespace platefit
