// A template's base direction (base_direction.h) against a search of its own:
// on pieces of a sphere and of a sine wave, no direction of a fine grid
// around it leaves every triangle's normal nearer than the one found does
// (the smallest cosine, within a hundredth of a degree or so); and a patch
// whose normals face every way has its mean kept.
#include <doctest/doctest.h>

#include <cmath>
#include <numbers>

#include "mesh/unit_vector.h"
#include "planning/template/base_direction.h"
#include "support/synthetic_surfaces.h"

using namespace platefit;

namespace {

// The triangles of the mesh whose middles `keep` says to keep.
template <typename Keep> TriMesh piece(const TriMesh& mesh, Keep keep)
{
    TriMesh part;
    part.positions = mesh.positions;
    for (const glm::uvec3& t : mesh.triangles) {
        if (keep((mesh.positions[t.x] + mesh.positions[t.y] + mesh.positions[t.z]) / 3.0f)) {
            part.triangles.push_back(t);
        }
    }
    return part;
}

// The largest smallest cosine over directions within `spread` degrees of
// about, on a grid of steps of a tenth of a degree each way.
float bestOnGrid(const TriMesh& mesh, const glm::vec3& about, float spread)
{
    const glm::vec3 e1 = glm::normalize(glm::cross(about, std::abs(about.x) < 0.9f ? glm::vec3(1, 0, 0)
                                                                                   : glm::vec3(0, 1, 0)));
    const glm::vec3 e2 = glm::cross(about, e1);
    float best = -1.0f;
    const int steps = int(spread * 10.0f);
    for (int i = -steps; i <= steps; ++i) {
        for (int j = -steps; j <= steps; ++j) {
            const glm::vec3 d = glm::normalize(about + std::tan(glm::radians(0.1f * float(i))) * e1 +
                                               std::tan(glm::radians(0.1f * float(j))) * e2);
            best = std::max(best, leastCosine(mesh, d));
        }
    }
    return best;
}

} // namespace

TEST_CASE("the base's direction leaves the top's normals no nearer than any direction around it does")
{
    const glm::vec3 tilted = glm::normalize(glm::vec3(0.3f, -0.5f, 0.8f));
    // A cap of a sphere about a tilted axis, cut off-centre; a piece of a sine wave.
    const TriMesh cap = piece(test::sphereMesh(50.0f, 5), [&](const glm::vec3& p) {
        return glm::dot(glm::normalize(p), tilted) > std::cos(glm::radians(35.0f)) && p.x < 20.0f;
    });
    const TriMesh wave = piece(test::sineWaveMesh(4.0f, 40.0f, 100.0f),
                               [](const glm::vec3& p) { return std::abs(p.x) < 25.0f && std::abs(p.y) < 30.0f; });
    for (const TriMesh* mesh : {&cap, &wave}) {
        REQUIRE(mesh->triangles.size() > 100);
        const BaseDirection found = heightFieldDirection(*mesh);
        CHECK(std::abs(glm::length(found.up) - 1.0f) < 1e-5f);
        CHECK(found.leastCosine == doctest::Approx(leastCosine(*mesh, found.up)).epsilon(1e-6));
        CHECK(found.leastCosine > 0.5f);
        // Within 3 degrees of it there is nothing better, on a grid as fine
        // as a tenth of a degree (which may fall a little short of it).
        const float grid = bestOnGrid(*mesh, found.up, 3.0f);
        CHECK(found.leastCosine >= grid - 1e-4f);
        CHECK(grid >= found.leastCosine - 2e-3f);
    }
    // A whole sphere: no direction has every normal facing it; the mean
    // (of no length here, so +z) is kept, and its cosine is -1 or near it.
    const TriMesh sphere = test::sphereMesh(50.0f, 3);
    const BaseDirection round = heightFieldDirection(sphere);
    CHECK(round.leastCosine < -0.95f);
}
