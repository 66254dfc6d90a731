// Zooming toward the cursor and framing part of the scene: the bone point
// under the cursor stays under it (within a pixel) however far the wheel
// zooms, and framing a plate keeps the scene's clip planes.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <memory>

#include "planning/bone/surface.h"
#include "render/camera.h"
#include "support/synthetic_surfaces.h"

using namespace platefit;

namespace {

const glm::ivec2 viewport{900, 670};

float aspect() { return static_cast<float>(viewport.x) / static_cast<float>(viewport.y); }

std::shared_ptr<const Surface> ballSurface()
{
    auto surface = Surface::build(std::make_shared<const TriMesh>(test::sphereMesh(50.0f, 4)));
    REQUIRE(surface.ok());
    return *surface;
}

// A camera as the viewer sets it up for a 100 mm ball, turned a little so
// nothing lines up with the axes.
Camera ballCamera(const Surface& surface)
{
    Camera camera;
    camera.frame(surface.bounds(), aspect());
    camera.orbit({450, 335}, {520, 290}, viewport);
    return camera;
}

float pixelDistance(const Camera& camera, glm::vec3 point, glm::vec2 pixel)
{
    return glm::length(glm::vec2(camera.project(point, viewport)) - pixel);
}

} // namespace

TEST_CASE("the wheel zooms toward the cursor: the bone point under it stays under it")
{
    auto surface = ballSurface();
    for (const glm::vec2 cursor : {glm::vec2(360.5f, 250.5f), glm::vec2(560.5f, 410.5f)}) {
        Camera camera = ballCamera(*surface);
        auto hit = surface->pick(camera.rayThroughPixel(cursor, viewport));
        REQUIRE(hit.has_value());
        const glm::vec3 point = hit->point;
        const float distance = camera.distance();
        for (int notch = 0; notch < 12; ++notch) { // 12 notches in, as the viewer's wheel (1.15 each)
            camera.zoomToward(point, 1.15f);
            CHECK(pixelDistance(camera, point, cursor) < 1.0f);
        }
        CHECK(camera.distance() < distance / 4.0f); // it did zoom
        // Still the same point of the bone under the cursor, not one behind it.
        auto again = surface->pick(camera.rayThroughPixel(cursor, viewport));
        REQUIRE(again.has_value());
        CHECK(glm::distance(again->point, point) < 0.05f);
        for (int notch = 0; notch < 12; ++notch) {
            camera.zoomToward(point, 1.0f / 1.15f);
            CHECK(pixelDistance(camera, point, cursor) < 1.0f);
        }
        CHECK(camera.distance() == doctest::Approx(distance).epsilon(1e-3));

        // The old zoom (toward the window centre) moves that point away from the cursor.
        Camera centred = ballCamera(*surface);
        centred.zoom(std::pow(1.15f, 3.0f));
        CHECK(pixelDistance(centred, point, cursor) > 20.0f);
    }
}

TEST_CASE("zooming in as far as the wheel goes stops in front of the point, which stays drawn")
{
    auto surface = ballSurface();
    Camera camera = ballCamera(*surface);
    const glm::vec2 cursor(380.5f, 420.5f);
    auto hit = surface->pick(camera.rayThroughPixel(cursor, viewport));
    REQUIRE(hit.has_value());
    for (int notch = 0; notch < 200; ++notch) {
        camera.zoomToward(hit->point, 1.15f);
    }
    const glm::vec3 projected = camera.project(hit->point, viewport);
    CHECK(projected.z > 0.0f); // inside the clip planes
    CHECK(projected.z < 1.0f);
    CHECK(pixelDistance(camera, hit->point, cursor) < 1.0f);
    CHECK(glm::distance(camera.eye(), hit->point) < 0.05f * camera.sceneRadius()); // it did zoom far in
}

TEST_CASE("away from the bone the wheel zooms toward the point at the pivot's depth")
{
    auto surface = ballSurface();
    Camera camera = ballCamera(*surface);
    const glm::vec2 corner(20.5f, 30.5f); // beside the ball: no surface under it
    REQUIRE_FALSE(surface->pick(camera.rayThroughPixel(corner, viewport)).has_value());
    const glm::vec3 point = camera.pointAtPivotDepth(corner, viewport);
    CHECK(pixelDistance(camera, point, corner) < 1e-2f);
    CHECK(glm::dot(point - camera.eye(), camera.forward()) ==
          doctest::Approx(camera.distance()).epsilon(1e-4));
    camera.zoomToward(point, 1.15f);
    CHECK(pixelDistance(camera, point, corner) < 1.0f);
}

TEST_CASE("framing a plate centres and fits it, keeping the orientation and the scene's clip planes")
{
    auto surface = ballSurface();
    Camera camera = ballCamera(*surface);
    const glm::quat orientation = camera.orientation();
    const float sceneRadius = camera.sceneRadius();
    const Box plate{{30.0f, -12.0f, 35.0f}, {42.0f, 12.0f, 37.0f}}; // a 24 mm plate on the ball's side
    camera.focus(plate, aspect());
    CHECK(glm::distance(camera.pivot(), plate.centre()) < 1e-4f);
    CHECK(std::abs(glm::dot(camera.orientation(), orientation)) > 1.0f - 1e-6f);
    CHECK(camera.sceneRadius() == sceneRadius);
    // Every corner of the plate's box is in the view, and the box fills a good part of it.
    float widest = 0.0f;
    for (int corner = 0; corner < 8; ++corner) {
        const glm::vec3 p{corner & 1 ? plate.max.x : plate.min.x, corner & 2 ? plate.max.y : plate.min.y,
                          corner & 4 ? plate.max.z : plate.min.z};
        const glm::vec3 pixel = camera.project(p, viewport);
        CHECK(pixel.x >= 0.0f);
        CHECK(pixel.y >= 0.0f);
        CHECK(pixel.x <= static_cast<float>(viewport.x));
        CHECK(pixel.y <= static_cast<float>(viewport.y));
        CHECK(pixel.z > 0.0f);
        CHECK(pixel.z < 1.0f);
        widest = std::max(widest, pixelDistance(camera, p, glm::vec2(viewport) * 0.5f));
    }
    CHECK(widest > 0.25f * static_cast<float>(viewport.y));
    // The ball's far side is still inside the clip planes (framing the whole ball would have set them).
    const glm::vec3 farSide = camera.project(50.0f * camera.forward(), viewport);
    CHECK(farSide.z < 1.0f);
}
