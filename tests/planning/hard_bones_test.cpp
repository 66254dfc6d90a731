// The hard bones of the property test are what their documentation says: each
// one closed, outward and in one piece (also as the STL the command lines open),
// and its feature where the analytic shape puts it, found by rays.
#include <doctest/doctest.h>

#include <cmath>
#include <stdexcept>

#include "mesh/mesh_topology.h"
#include "planning/baseline_checks.h"
#include "planning/bone/bone.h"
#include "support/hard_bones.h"

using namespace platefit;

namespace {

const test::HardBone& bone(const std::string& name)
{
    for (const test::HardBone& b : test::hardBones()) {
        if (b.name == name) {
            return b;
        }
    }
    FAIL("no hard bone " << name);
    throw std::logic_error("unreachable");
}

// How far a ray goes before it meets the bone (infinity: it does not).
float hitDistance(const Surface& surface, glm::vec3 origin, glm::vec3 direction)
{
    const auto hit = surface.pick({origin, glm::normalize(direction)});
    return hit ? hit->distance : INFINITY;
}

// Within `tolerance` mm (facets and marching cubes' vertices stray by hundredths).
bool near(float value, float expected, float tolerance = 0.01f)
{
    return std::abs(value - expected) <= tolerance;
}

} // namespace

TEST_CASE("hard bones: each is one closed, outward shell, as built and as the STL a command line opens")
{
    for (const test::HardBone& b : test::hardBones()) {
        CAPTURE(b.name);
        const ShellCheck shell = checkShell(b.mesh);
        CHECK(shell.closedOutward());
        CHECK(shell.components == 1);
        CHECK(b.mesh.normals.size() == b.mesh.positions.size());
        const Expected<Bone> loaded = loadBone(SurfaceSource{test::writeHardBone(b)});
        REQUIRE_MESSAGE(loaded.ok(), (loaded.ok() ? "" : loaded.error()));
        const ShellCheck reloaded = checkShell(loaded->mesh());
        CHECK(reloaded.closedOutward());
        CHECK(reloaded.components == 1);
        CHECK(reloaded.volume == doctest::Approx(shell.volume).epsilon(1e-4));
        MESSAGE(b.name << ": " << b.mesh.triangles.size() << " triangles, " << shell.volume << " mm3");
    }
}

TEST_CASE("hard bones: the cracked spheres' cracks are as wide as documented at the mouth and 2 mm down, "
          "and 5 mm deep")
{
    for (const float width : {1.0f, 2.0f, 3.0f}) {
        test::CrackedSphere shape;
        shape.width = width;
        const auto surface = test::surfaceOf(bone("crack_" + std::to_string(int(width)) + "mm").mesh);
        CAPTURE(width);
        // Along the equator, at azimuths that fall between the rings' vertices too.
        for (const float azimuth : {0.0f, 0.37f, 1.9f, 4.05f}) {
            const glm::vec3 out{std::cos(azimuth), std::sin(azimuth), 0.0f};
            CAPTURE(azimuth);
            for (const float below : {0.05f, 2.0f}) {
                const glm::vec3 inCrack = (shape.edgeRho() - below) * out;
                const float across =
                    hitDistance(*surface, inCrack, {0, 0, 1}) + hitDistance(*surface, inCrack, {0, 0, -1});
                CHECK(near(across, shape.widthAt(below)));
            }
            // The walls overhang: 2 mm down the crack is 0.4 mm wider than at its mouth.
            CHECK(near(shape.widthAt(2.0f) - shape.widthAt(0.0f), 0.4f));
            // Straight in along the equator: the floor, 5 mm below the sphere.
            CHECK(near(hitDistance(*surface, 60.0f * out, -out), 60.0f - shape.floorRho()));
        }
        // Away from the crack it is the sphere of r = 50 (facets at most 0.01 mm inside it).
        CHECK(near(hitDistance(*surface, {0, 0, 80}, {0, 0, -1}), 30.0f));
        CHECK(near(hitDistance(*surface, {70, 0, 30}, {-1, 0, 0}), 70.0f - 40.0f));
    }
}

TEST_CASE("hard bones: the concave corners meet at their angle, the ridge's flanks at 60 deg, the thin wall "
          "is 1.5 mm thick, the slab's holes go through")
{
    for (const float angle : {80.0f, 110.0f}) {
        test::ConcaveCorner corner;
        corner.angleDeg = angle;
        const auto surface = test::surfaceOf(bone("corner_" + std::to_string(int(angle))).mesh);
        CAPTURE(angle);
        const auto floor = surface->pick({{-30.0f, 3.0f, 20.0f}, {0, 0, -1}});
        REQUIRE(floor);
        CHECK(near(floor->point.z, 0.0f));
        CHECK(test::degreesBetween(floor->normal, {0, 0, 1}) < 0.5f);
        // 5 mm off the wall's face, 25 mm up it: the face 5 mm away, along its normal.
        const glm::vec3 offWall = 25.0f * corner.wallDirection() + 5.0f * corner.wallNormal();
        const auto wall = surface->pick({offWall, -corner.wallNormal()});
        REQUIRE(wall);
        CHECK(near(wall->distance, 5.0f));
        CHECK(test::degreesBetween(wall->normal, corner.wallNormal()) < 0.5f);
        // The angle between the free floor (toward -x) and the wall, through the air.
        CHECK(test::degreesBetween({-1, 0, 0}, corner.wallDirection()) == doctest::Approx(angle));
    }
    {
        const test::Ridge ridge;
        const auto surface = test::surfaceOf(bone("ridge_60").mesh);
        // Halfway up a flank, the plane through the crest and the flank's foot.
        const auto flank = surface->pick({{0.5f * ridge.footX(), 0.0f, 50.0f}, {0, 0, -1}});
        REQUIRE(flank);
        CHECK(near(flank->point.z, 0.5f * ridge.height));
        CHECK(test::degreesBetween(flank->normal,
                                   {std::cos(glm::radians(30.0f)), 0, std::sin(glm::radians(30.0f))}) < 0.5f);
        // The crest is sharp up to a voxel: marching cubes cuts its tip by less than 0.6 mm.
        const auto crest = surface->pick({{0.0f, 1.0f, 50.0f}, {0, 0, -1}});
        REQUIRE(crest);
        CHECK(crest->point.z > ridge.height - 0.6f);
        CHECK(crest->point.z <= ridge.height + 1e-3f);
    }
    {
        const test::ThinWall wall;
        const auto surface = test::surfaceOf(bone("thin_wall_1_5mm").mesh);
        const glm::vec3 side{-10.0f, 2.0f, 0.5f * wall.height};
        const auto entry = surface->pick({side, {1, 0, 0}});
        REQUIRE(entry);
        CHECK(near(entry->point.x, -0.5f * wall.thickness));
        const auto exit = surface->pick({side, {1, 0, 0}, entry->distance + 1e-3f});
        REQUIRE(exit);
        CHECK(near(exit->distance - entry->distance, wall.thickness));
        const auto top = surface->pick({{0.0f, 2.0f, 40.0f}, {0, 0, -1}});
        REQUIRE(top);
        CHECK(near(top->point.z, wall.height, 0.05f));
    }
    {
        const test::HoledSlab slab;
        const auto surface = test::surfaceOf(bone("holed_slab").mesh);
        for (const test::HoledSlab::Hole& hole : slab.holes) {
            CAPTURE(hole.diameter);
            const glm::vec3 centre{hole.centre.x, hole.centre.y, -0.5f * slab.thickness};
            CHECK(std::isinf(hitDistance(*surface, centre + glm::vec3(0, 0, 20), {0, 0, -1})));
            // The hole's wall, faceted by the 0.3 mm voxels.
            CHECK(near(hitDistance(*surface, centre, {1, 0, 0}), 0.5f * hole.diameter, 0.03f));
            CHECK(near(hitDistance(*surface, centre, {0, 1, 0}), 0.5f * hole.diameter, 0.03f));
            const glm::vec3 beside = centre + glm::vec3(0.5f * hole.diameter + 0.5f, 0.0f, 20.0f);
            CHECK(near(hitDistance(*surface, beside, {0, 0, -1}), 20.0f - 0.5f * slab.thickness));
        }
    }
}
