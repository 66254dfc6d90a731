// Rigid copies of a part found in a mesh: moved and turned copies are, a mirror
// image, a copy with one vertex off and a copy with its triangles changed are not.
#include <doctest/doctest.h>

#include <cmath>

#include "mesh/rigid_copies.h"
#include "support/synthetic_surfaces.h"

using namespace platefit;

namespace {

// part moved by rotation about `axis` by `degrees` and then by `shift`.
TriMesh moved(const TriMesh& part, glm::vec3 axis, float degrees, glm::vec3 shift)
{
    TriMesh copy = part;
    const float a = glm::radians(degrees);
    const glm::vec3 k = glm::normalize(axis);
    for (glm::vec3& p : copy.positions) {
        // Rodrigues' rotation.
        p = p * std::cos(a) + glm::cross(k, p) * std::sin(a) + k * glm::dot(k, p) * (1.0f - std::cos(a)) +
            shift;
    }
    return copy;
}

} // namespace

TEST_CASE("moved and turned copies of a part are found; a mirror image, a bent or a changed copy is not")
{
    const TriMesh part = test::gridBoxMesh({0, 0, 0}, {5, 5, 1}, 0.5f);
    TriMesh mesh = test::gridBoxMesh({-20, -20, -20}, {-15, -15, -15}, 1.0f); // something else first
    const auto first = static_cast<std::uint32_t>(mesh.triangles.size());
    appendMesh(mesh, moved(part, {1, 2, 3}, 37.0f, {100, -40, 7}));
    appendMesh(mesh, moved(part, {0, 0, 1}, 180.0f, {30, 0, 0}));
    TriMesh mirrored = part;
    for (glm::vec3& p : mirrored.positions) {
        p.x = -p.x;
    }
    appendMesh(mesh, mirrored);
    TriMesh bent = moved(part, {0, 1, 0}, 10.0f, {0, 50, 0});
    bent.positions[7].z += 1e-3f;
    appendMesh(mesh, bent);
    TriMesh changed = moved(part, {0, 1, 0}, 10.0f, {0, 80, 0});
    std::swap(changed.triangles[3].y, changed.triangles[3].z);
    appendMesh(mesh, changed);

    const auto copies = findRigidCopies(mesh, {&part}, 5e-5f);
    const auto count = static_cast<std::uint32_t>(part.triangles.size());
    REQUIRE(copies.size() == 2);
    CHECK(copies[0].first == first);
    CHECK(copies[0].count == count);
    CHECK(copies[1].first == first + count);
    // A tolerance wide enough for the bent vertex takes it too.
    CHECK(findRigidCopies(mesh, {&part}, 2e-3f).size() == 3);
    CHECK(findRigidCopies(part, {}, 1e-4f).empty());
    const TriMesh none;
    CHECK(findRigidCopies(part, {&none}, 1e-4f).empty());
    // Two parts in one pass: the part and the box before it.
    const TriMesh before = test::gridBoxMesh({-20, -20, -20}, {-15, -15, -15}, 1.0f);
    CHECK(findRigidCopies(mesh, {&before, &part}, 5e-5f).size() == 3);
}
