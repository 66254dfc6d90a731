// The outer pick against shapes whose answer is known: on a slab it lands
// where Surface::pick does; in the slab's through-gap (a far wall seen through
// it, or the inside of the bone, or nothing) it lands in the gap at the front
// surface's level; on the floor of a concave corner, a bowl or a wave's trough
// it stays on the floor; a ray that sees no outer surface says so. Points typed
// in a gap snap to its outer level, points near bone as snapToSurface has them.
#include <doctest/doctest.h>

#include <cmath>

#include "planning/baseline_checks.h"
#include "planning/bone/outer_pick.h"
#include "support/synthetic_surfaces.h"

using namespace platefit;

namespace {

constexpr float kHalfGap = 1.5f; // the slab's gap |x| < 1.5, its front z = 0

Ray downFrom(glm::vec3 origin, glm::vec3 direction = {0, 0, -1}) { return {origin, direction}; }

// The ray's point at height z (the slab's front plane is z = 0).
glm::vec3 atHeight(const Ray& ray, float z)
{
    return ray.origin + (z - ray.origin.z) / ray.direction.z * ray.direction;
}

// Lands exactly where Surface::pick does, on bone.
void checkOnBone(const Surface& surface, const Ray& ray)
{
    const auto pick = surface.pick(ray);
    REQUIRE(pick);
    const auto outer = pickOuterSurface(surface, ray);
    REQUIRE_MESSAGE(outer.ok(), (outer.ok() ? "" : outer.error()));
    CHECK_FALSE(outer->inGap);
    CHECK(outer->point == pick->point);
    CHECK(outer->normal == pick->normal);
    CHECK(outer->triangle == std::optional(pick->triangle));
    CHECK(outer->distance == pick->distance);
}

// Lands in the slab's gap, on the ray, within 0.5 mm of the front plane, normal +Z.
void checkInGap(const Surface& surface, const Ray& ray)
{
    const auto outer = pickOuterSurface(surface, ray);
    REQUIRE_MESSAGE(outer.ok(), (outer.ok() ? "" : outer.error()));
    CHECK(outer->inGap);
    CHECK_FALSE(outer->triangle);
    CHECK(std::abs(outer->point.z) < 0.5f);
    CHECK(glm::distance(outer->point, atHeight(ray, outer->point.z)) < 1e-3f); // on the ray
    CHECK(std::abs(outer->point.x) < kHalfGap);
    CHECK(test::degreesBetween(outer->normal, {0, 0, 1}) < 5.0f);
    CHECK(glm::distance(ray.origin + outer->distance * ray.direction, outer->point) < 1e-3f);
}

// A closed box with the front's triangles over |x| < halfGap removed: through the
// opening the inside of its back face shows (a back face, 10 mm down).
TriMesh openedBox()
{
    TriMesh box = test::gridBoxMesh({-30, -30, -10}, {30, 30, 0}, 0.5f);
    std::vector<glm::uvec3> kept;
    for (const glm::uvec3& t : box.triangles) {
        const glm::vec3 centroid = (box.positions[t.x] + box.positions[t.y] + box.positions[t.z]) / 3.0f;
        if (!(centroid.z > -1e-3f && std::abs(centroid.x) < kHalfGap)) {
            kept.push_back(t);
        }
    }
    box.triangles = std::move(kept);
    computeVertexNormals(box);
    return box;
}

} // namespace

TEST_CASE("on the slab's front the outer pick is Surface::pick's hit, face-on or at a slant")
{
    const auto slab = test::surfaceOf(test::gappedSlabMesh(kHalfGap));
    checkOnBone(*slab, downFrom({10.3f, 2.7f, 50.0f}));
    checkOnBone(*slab, downFrom({-5.1f, -8.2f, 50.0f}));
    checkOnBone(*slab, downFrom({4.2f, 0.0f, 50.0f}, glm::normalize(glm::vec3(0.4f, 0.2f, -1.0f))));
    // Beside the gap (1 mm from its rim), on the bone.
    checkOnBone(*slab, downFrom({2.5f, 3.0f, 50.0f}));
    checkOnBone(*slab, downFrom({-2.5f, 3.0f, 50.0f}, glm::normalize(glm::vec3(-0.3f, 0.1f, -1.0f))));
}

TEST_CASE("in the slab's gap the pick lands at the front's level, not on the far wall behind")
{
    const auto slab = test::surfaceOf(test::gappedSlabMesh(kHalfGap));
    // Face-on, across the gap's width; the first hit is the far wall 60 mm down.
    for (const float x : {-1.2f, -0.5f, 0.0f, 0.7f, 1.3f}) {
        CAPTURE(x);
        const Ray ray = downFrom({x, 3.1f, 40.0f});
        REQUIRE(slab->pick(ray));
        CHECK(slab->pick(ray)->point.z < -59.0f);
        checkInGap(*slab, ray);
    }
    // At a slant along the gap (still through it), and across it onto a wall
    // 5.6 mm below the rim: the wall seen in the gap is not the outer surface.
    checkInGap(*slab, downFrom({0.0f, 0.0f, 40.0f}, glm::normalize(glm::vec3(0.0f, 0.5f, -1.0f))));
    const Ray slanted{{-10.72f, 0.0f, 40.0f},
                      glm::normalize(glm::vec3(std::tan(glm::radians(15.0f)), 0, -1))};
    REQUIRE(slab->pick(slanted));
    CHECK(slab->pick(slanted)->point.z < -4.0f);
    checkInGap(*slab, slanted);
}

TEST_CASE("through a gap onto the inside of the bone, or onto nothing, the pick lands in the gap")
{
    const auto opened = test::surfaceOf(openedBox());
    const Ray ray = downFrom({0.3f, 1.0f, 30.0f});
    const auto first = opened->pick(ray);
    REQUIRE(first);
    CHECK(glm::dot(opened->faceNormal(first->triangle), ray.direction) > 0.0f); // the back face
    checkInGap(*opened, ray);

    const auto slot = test::surfaceOf(test::slotPlaneMesh(100.0f, kHalfGap, 0.5f));
    const Ray throughSlot = downFrom({-0.4f, 7.0f, 30.0f});
    REQUIRE_FALSE(slot->pick(throughSlot));
    checkInGap(*slot, throughSlot);
}

TEST_CASE("the floor of a concave corner, a bowl or a wave's trough is bone: the pick stays on it")
{
    // The wall x = 0 rises beside the floor z = 0: nearer on one side only.
    const auto corner = test::surfaceOf(test::concaveCornerMesh(0.5f));
    checkOnBone(*corner, downFrom({-1.0f, 0.0f, 30.0f}));
    checkOnBone(*corner, downFrom({-8.0f, 0.0f, 30.0f}, glm::normalize(glm::vec3(0.6f, 0.0f, -1.0f))));
    checkOnBone(*corner, downFrom({-30.0f, 0.0f, 10.0f}, glm::normalize(glm::vec3(1.0f, 0.1f, -0.35f))));
    // A wide bowl (its rim 3.4 mm above the floor 14 mm out), face-on and at a slant.
    const auto bowl = test::surfaceOf(test::bowlMesh(30.0f, 40.0f, 0.5f));
    checkOnBone(*bowl, downFrom({0.2f, 0.1f, 40.0f}));
    checkOnBone(*bowl, downFrom({-12.0f, 0.0f, 40.0f}, glm::normalize(glm::vec3(0.3f, 0.0f, -1.0f))));
    // A trough 5 mm deep whose sides rise 3.5 mm within 4 mm of it on both
    // sides: nearer surface on opposite sides, but no step to it.
    const auto wave = test::surfaceOf(test::sineWaveMesh(5.0f, 20.0f, 100.0f, 0.25f));
    checkOnBone(*wave, downFrom({-5.0f, 0.3f, 30.0f}));
    checkOnBone(*wave, downFrom({-5.0f, 0.3f, 30.0f}, glm::normalize(glm::vec3(0.2f, 0.1f, -1.0f))));
    // A groove shallower than kMinGapDepthMm: its floor is bone.
    const auto groove = test::surfaceOf(test::grooveMesh(2.0f, 2.5f, 100.0f, 0.5f));
    checkOnBone(*groove, downFrom({0.1f, 0.0f, 30.0f}));
}

TEST_CASE("a ray that sees no outer surface says so")
{
    const auto slab = test::surfaceOf(test::gappedSlabMesh(kHalfGap));
    const auto past = pickOuterSurface(*slab, downFrom({0.0f, 0.0f, 40.0f}, {0, 0, 1}));
    REQUIRE_FALSE(past.ok());
    CHECK(past.error() == "no bone there");
    // From inside a closed box: only its inside, on every side.
    const auto box = test::surfaceOf(test::gridBoxMesh({-20, -20, -20}, {20, 20, 20}, 1.0f));
    const auto inside = pickOuterSurface(*box, downFrom({0.5f, 0.2f, 0.0f}));
    REQUIRE_FALSE(inside.ok());
    CHECK(inside.error().find("only its inside") != std::string::npos);
    // A slot wider than the reach is no gap to land in.
    const auto wide = test::surfaceOf(test::slotPlaneMesh(100.0f, 8.0f, 0.5f));
    CHECK_FALSE(pickOuterSurface(*wide, downFrom({0.0f, 0.0f, 30.0f})).ok());
    CHECK(pickOuterSurface(*wide, downFrom({0.0f, 0.0f, 30.0f}), 10.0f).ok());
    // Nonsense rays are refused, not traced.
    CHECK_FALSE(pickOuterSurface(*slab, {{0, 0, 40}, {0, 0, 0}}).ok());
    CHECK_FALSE(pickOuterSurface(*slab, {{NAN, 0, 40}, {0, 0, -1}}).ok());
}

TEST_CASE("a point typed in the gap snaps to the front's level; near the bone as snapToSurface has it")
{
    const auto slab = test::surfaceOf(test::gappedSlabMesh(kHalfGap));
    // In the gap at the front's level, below it, and a little above it.
    for (const glm::vec3 typed :
         {glm::vec3(0.0f, 2.0f, 0.0f), glm::vec3(0.4f, -3.0f, -4.0f), glm::vec3(-0.6f, 5.0f, 1.5f)}) {
        CAPTURE(typed);
        const auto snapped = snapToOuterSurface(*slab, typed, "the centre");
        REQUIRE(snapped.ok());
        CHECK(snapped->inGap);
        CHECK(std::abs(snapped->point.z) < 0.5f);
        // Straight up or down to the level (the walls around the point lean the normal a little).
        CHECK(std::abs(snapped->point.x - typed.x) < 0.5f);
        CHECK(std::abs(snapped->point.y - typed.y) < 0.1f);
        CHECK(std::abs(snapped->point.x) < kHalfGap);
        CHECK(test::degreesBetween(snapped->normal, {0, 0, 1}) < 5.0f);
        // Snapped again, it stays (a plan's centre rebuilds the same plate).
        const auto again = snapToOuterSurface(*slab, snapped->point, "the centre");
        REQUIRE(again.ok());
        CHECK(glm::distance(again->point, snapped->point) < 1e-3f);
    }
    // On or near the bone: exactly snapToSurface's point.
    for (const glm::vec3 typed : {glm::vec3(6.0f, 2.0f, 0.0f), glm::vec3(6.0f, 2.0f, 1.5f),
                                  glm::vec3(-2.0f, 1.0f, 0.7f), glm::vec3(20.0f, 0.0f, -4.0f)}) {
        CAPTURE(typed);
        const auto nearest = snapToSurface(*slab, typed, "the centre");
        const auto snapped = snapToOuterSurface(*slab, typed, "the centre");
        REQUIRE(nearest.ok());
        REQUIRE(snapped.ok());
        CHECK_FALSE(snapped->inGap);
        CHECK(snapped->point == nearest->point);
        CHECK(snapped->normal == nearest->normal);
    }
    // Too far from any bone: snapToSurface's message.
    const auto far = snapToOuterSurface(*slab, {0.0f, 0.0f, 30.0f}, "the centre");
    REQUIRE_FALSE(far.ok());
    CHECK(far.error() == snapToSurface(*slab, {0.0f, 0.0f, 30.0f}, "the centre").error());
}
