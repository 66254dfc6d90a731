// Points in a gap in the viewer's state: on a thick slab with a through-gap
// (|x| < 1.5, its front z = 0), a centre and a fracture line's points placed in
// the gap stay there, at the front's level; when the bone's surface is rebuilt
// (a new threshold moves it) they stay in the gap at its new level, where
// closest points would have pulled them onto a rim.
#include <doctest/doctest.h>

#include <cmath>

#include "app/model/app_state.h"
#include "app_fixtures.h"
#include "mesh/mesh_io.h"
#include "support/synthetic_surfaces.h"
#include "support/test_files.h"

namespace platefit {
namespace {

constexpr float kHalfGap = 1.5f;

// The gapped slab saved as folder/name, its front raised to z = front.
std::filesystem::path writeSlab(const std::filesystem::path& folder, const std::string& name, float front)
{
    TriMesh mesh = test::gappedSlabMesh(kHalfGap);
    for (glm::vec3& p : mesh.positions) {
        p.z += front;
    }
    const auto path = folder / name;
    REQUIRE(writeStl(path, mesh).ok());
    return path;
}

void checkInGap(const glm::vec3& p, float front)
{
    CAPTURE(p);
    CHECK(std::abs(p.x) < kHalfGap);
    CHECK(std::abs(p.z - front) < 0.05f);
}

} // namespace

TEST_CASE("a centre and a line's points in a gap stay in it, also when the surface is rebuilt")
{
    auto folder = test::scratchDir("app_state_gap");
    AppState state(test::builtinCatalog());
    REQUIRE(state.openBone(writeSlab(folder, "slab.stl", 0.0f)).ok());
    REQUIRE(state.placeAt({0.2f, 3.0f, 0.0f}).ok());
    checkInGap(state.current().planned.centre, 0.0f);
    CHECK(state.current().geometry.problem.empty());
    REQUIRE(state.addFracturePoint({0.0f, -10.0f, 0.0f}).ok());
    REQUIRE(state.addFracturePoint({-0.3f, 10.0f, 0.0f}).ok());
    REQUIRE(state.endFractureLine().ok());
    for (const glm::vec3& point : state.fractures()[0].points) {
        checkInGap(point, 0.0f);
    }

    auto raised = loadBone({writeSlab(folder, "raised.stl", 0.4f), 1.0f, std::nullopt, 1, false});
    REQUIRE(raised.ok());
    state.replaceBone(std::move(*raised));
    checkInGap(state.current().planned.centre, 0.4f);
    CHECK(std::abs(state.current().planned.centre.y - 3.0f) < 0.05f);
    CHECK(state.current().geometry.problem.empty());
    REQUIRE(state.fractures().size() == 1);
    for (const glm::vec3& point : state.fractures()[0].points) {
        checkInGap(point, 0.4f);
    }
}

} // namespace platefit
