#include "support/fragment_shapes.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <span>
#include <stdexcept>
#include <string>

#include "mesh/mesh_io.h"
#include "mesh/subdivide.h"
#include "planning/bone/surface.h"
#include "planning/fragments/fragment_poses.h"
#include "support/test_meshes.h"
#include "support/synthetic_surfaces.h"
#include "support/test_files.h"

namespace platefit::test {

TriMesh symmetricBlobMesh(const RigidMotion& placed, int subdivisions)
{
    TriMesh mesh = sphereMesh(1.0f, subdivisions);
    for (glm::vec3& p : mesh.positions) {
        const glm::vec3 u = glm::normalize(p);
        // Even in u.x (the symmetry), odd in u.y and u.z (no other).
        const float radius =
            40.0f * (1.0f + 0.18f * u.y * u.z + 0.12f * u.z * u.z * u.z + 0.1f * u.y * u.y * u.y -
                     0.15f * u.x * u.x + 0.08f * u.x * u.x * u.y + 0.05f * std::sin(3.0f * u.z));
        p = placed.apply(radius * u);
    }
    computeVertexNormals(mesh);
    return mesh;
}

TriMesh cutFree(const TriMesh& mesh, const glm::vec3& centre, float radius, float gap)
{
    TriMesh cut;
    cut.positions = mesh.positions;
    const auto nearSphere = [&](std::uint32_t v) {
        return std::abs(glm::length(mesh.positions[v] - centre) - radius) < gap / 2.0f;
    };
    for (const glm::uvec3& t : mesh.triangles) {
        const auto inside = [&](std::uint32_t v) { return glm::length(mesh.positions[v] - centre) < radius; };
        const bool straddles = inside(t.y) != inside(t.x) || inside(t.z) != inside(t.x);
        if (!nearSphere(t.x) && !nearSphere(t.y) && !nearSphere(t.z) && !straddles) {
            cut.triangles.push_back(t);
        }
    }
    computeVertexNormals(cut);
    return cut;
}

RigidMotion blobPlacement() { return {rotationAbout({0.0, 0.6, 0.8}, 5.0), glm::dvec3(3.0, 0.0, 0.0)}; }

DisplacedBlob displacedBlob()
{
    DisplacedBlob blob;
    blob.site = blobPlacement().apply(glm::vec3(30.0f, 8.0f, 10.0f));
    blob.home = cutFree(symmetricBlobMesh(blobPlacement()), blob.site, 16.0f, 2.0f);
    const std::vector<Fragment> fragments = findFragments(blob.home);
    if (fragments.size() != 2) {
        throw std::runtime_error("test set-up: the blob's cut made " + std::to_string(fragments.size()) +
                                 " pieces");
    }
    blob.piece = fragments[1].triangles;
    const FragmentPose pose{2, std::uint32_t(blob.piece.size()),
                            motionFromAngles({4.8, 0.0, 6.4}, {0.0, 4.0, 0.0}, fragments[1].centre)};
    blob.displaced = *posedMesh(blob.home, fragments, std::span(&pose, 1));
    return blob;
}

std::optional<CheekCut> skullCheekCut()
{
    const auto path = sharedDataDir() / "skull_yahoo.stl";
    if (!std::filesystem::exists(path)) {
        return std::nullopt;
    }
    auto loaded = loadMesh(path);
    if (!loaded) {
        throw std::runtime_error("test set-up: " + loaded.error());
    }
    const auto whole = Surface::build(std::make_shared<const TriMesh>(loaded->mesh));
    CheekCut cut;
    cut.eyeward = glm::normalize(glm::vec3(-1.0f, -1.0f, 0.0f));
    const auto cheek = whole ? (*whole)->pick({{-200.0f, -200.0f, 0.0f}, -cut.eyeward}) : std::nullopt;
    if (!cheek) {
        throw std::runtime_error("test set-up: no cheek where the skull's should be");
    }
    cut.cheek = cheek->point;
    cut.cut = cutFree(loaded->mesh, cut.cheek, 14.0f, 2.0f);
    return cut;
}

double rmsFromHome(const TriMesh& home, const TriMesh& mesh, const std::vector<std::uint32_t>& triangles,
                   const RigidMotion& moved)
{
    if (mesh.triangles.size() != home.triangles.size()) {
        return std::numeric_limits<double>::infinity();
    }
    double squares = 0.0;
    for (const std::uint32_t t : triangles) {
        for (int k = 0; k < 3; ++k) {
            const glm::dvec3 now = moved.apply(glm::dvec3(mesh.positions[mesh.triangles[t][k]]));
            squares += std::pow(glm::length(now - glm::dvec3(home.positions[home.triangles[t][k]])), 2.0);
        }
    }
    return std::sqrt(squares / double(3 * std::max<std::size_t>(1, triangles.size())));
}

TriMesh splittableBar()
{
    return subdivideMidpoint(boxMesh({-20, -5, 0}, {20, 5, 6}), 4);
}

} // namespace platefit::test
