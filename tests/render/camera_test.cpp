// The camera's math: projections and rays agree, presets look where they should,
// the trackball never flips, pan and zoom do what the mouse asks.
#include <doctest/doctest.h>

#include <glm/gtc/quaternion.hpp>

#include "render/camera.h"

using namespace platefit;

namespace {

const glm::ivec2 viewport{800, 600};

Camera framedCamera()
{
    Camera camera;
    camera.frame(Box{{-20, -45, -25}, {20, 45, 25}}, 800.0f / 600.0f);
    return camera;
}

float distanceToRay(const Ray& ray, glm::vec3 p)
{
    const glm::vec3 d = glm::normalize(ray.direction);
    const glm::vec3 v = p - ray.origin;
    return glm::length(v - glm::dot(v, d) * d);
}

} // namespace

TEST_CASE("the ray through a projected point passes through the point")
{
    Camera camera = framedCamera();
    camera.orbit({400, 300}, {520, 240}, viewport);
    for (const glm::vec3 p : {glm::vec3(0), glm::vec3(15, -30, 10), glm::vec3(-18, 40, -20)}) {
        const glm::vec3 pixel = camera.project(p, viewport);
        CHECK(pixel.z > 0.0f);
        CHECK(pixel.z < 1.0f);
        CHECK(distanceToRay(camera.rayThroughPixel(glm::vec2(pixel), viewport), p) < 1e-3f);
    }
    // Pixels grow right and down from the top-left corner.
    const glm::vec3 centre = camera.project(camera.pivot(), viewport);
    const glm::vec3 above = camera.project(camera.pivot() + 10.0f * camera.up(), viewport);
    const glm::vec3 toRight = camera.project(camera.pivot() + 10.0f * camera.right(), viewport);
    CHECK(centre.x == doctest::Approx(400.0f).epsilon(1e-4));
    CHECK(centre.y == doctest::Approx(300.0f).epsilon(1e-4));
    CHECK(above.y < centre.y - 10.0f);
    CHECK(toRight.x > centre.x + 10.0f);
}

TEST_CASE("presets look along the patient's axes (z superior, -y anterior)")
{
    Camera camera = framedCamera();
    const auto close = [](glm::vec3 a, glm::vec3 b) { return glm::length(a - b) < 1e-5f; };

    camera.setPreset(ViewPreset::Coronal); // from the front: the face toward the viewer
    CHECK(close(camera.forward(), {0, 1, 0}));
    CHECK(close(camera.up(), {0, 0, 1}));
    CHECK(close(camera.right(), {1, 0, 0})); // the patient's left on the image's right

    camera.setPreset(ViewPreset::Sagittal);
    CHECK(close(camera.forward(), {-1, 0, 0}));
    CHECK(close(camera.up(), {0, 0, 1}));

    camera.setPreset(ViewPreset::Axial); // from above, anterior at the top of the image
    CHECK(close(camera.forward(), {0, 0, -1}));
    CHECK(close(camera.up(), {0, -1, 0}));

    camera.opposite(); // from below, still anterior up
    CHECK(close(camera.forward(), {0, 0, 1}));
    CHECK(close(camera.up(), {0, -1, 0}));
    camera.opposite();
    CHECK(close(camera.forward(), {0, 0, -1}));
}

TEST_CASE("the trackball turns over the poles without flipping and undoes itself")
{
    Camera camera = framedCamera();
    camera.setPreset(ViewPreset::Coronal);
    const glm::quat start = camera.orientation();

    // Drag straight up, many small steps: the camera goes over the top of the head.
    glm::vec3 previousUp = camera.up();
    glm::vec3 previousForward = camera.forward();
    for (int i = 0; i < 200; ++i) {
        camera.orbit({400, 320}, {400, 300}, viewport);
        CHECK(glm::dot(camera.up(), previousUp) > 0.99f);
        CHECK(glm::dot(camera.forward(), previousForward) > 0.99f);
        previousUp = camera.up();
        previousForward = camera.forward();
    }
    // Over the pole the screen's right stays the same: no sudden half turn.
    CHECK(glm::length(camera.right() - glm::vec3(1, 0, 0)) < 1e-3f);

    Camera back = framedCamera();
    back.setPreset(ViewPreset::Coronal);
    back.orbit({300, 200}, {520, 410}, viewport);
    back.orbit({520, 410}, {300, 200}, viewport);
    CHECK(std::abs(glm::dot(back.orientation(), start)) > 1.0f - 1e-5f);
}

TEST_CASE("dragging right turns the front of the scene to the right")
{
    Camera camera = framedCamera();
    camera.setPreset(ViewPreset::Coronal);
    const glm::vec3 front{0, -45, 0}; // nearest the eye
    const glm::vec3 before = camera.project(front, viewport);
    camera.orbit({400, 300}, {440, 300}, viewport);
    const glm::vec3 after = camera.project(front, viewport);
    CHECK(after.x > before.x + 5.0f);
    CHECK(after.y == doctest::Approx(before.y).epsilon(1e-3));
}

TEST_CASE("pan keeps the pivot under the mouse; zoom, rotate, frame and pivot")
{
    Camera camera = framedCamera();
    camera.orbit({400, 300}, {470, 350}, viewport);
    const glm::vec3 anchor = camera.pivot() + 7.0f * camera.right() - 4.0f * camera.up();
    const glm::vec3 before = camera.project(anchor, viewport);
    camera.pan({100, 100}, {160, 70}, viewport);
    const glm::vec3 after = camera.project(anchor, viewport);
    CHECK(after.x == doctest::Approx(before.x + 60.0f).epsilon(1e-3));
    CHECK(after.y == doctest::Approx(before.y - 30.0f).epsilon(1e-3));

    const float distance = camera.distance();
    camera.zoom(2.0f);
    CHECK(camera.distance() == doctest::Approx(distance / 2.0f));

    Camera turned = framedCamera();
    turned.rotateY(90.0f);
    CHECK(glm::length(turned.forward() - glm::vec3(-1, 0, 0)) < 1e-5f);
    turned.rotateX(90.0f); // the camera tilts up (the scene turns down)
    CHECK(glm::length(turned.forward() - glm::vec3(0, 0, 1)) < 1e-5f);

    Camera framed = framedCamera();
    framed.orbit({400, 300}, {600, 100}, viewport);
    framed.frame(Box{{-20, -45, -25}, {20, 45, 25}}, 800.0f / 600.0f);
    for (int i = 0; i < 8; ++i) {
        const glm::vec3 corner{(i & 1) ? 20 : -20, (i & 2) ? 45 : -45, (i & 4) ? 25 : -25};
        const glm::vec3 p = framed.project(corner, viewport);
        CHECK(p.x > 0.0f);
        CHECK(p.x < 800.0f);
        CHECK(p.y > 0.0f);
        CHECK(p.y < 600.0f);
        CHECK(p.z > 0.0f);
        CHECK(p.z < 1.0f);
    }

    const glm::vec3 picked{12, -30, 8};
    const float depth = glm::dot(picked - framed.eye(), framed.forward());
    framed.setPivot(picked);
    const glm::vec3 pickedAfter = framed.project(picked, viewport);
    CHECK(pickedAfter.x == doctest::Approx(400.0f).epsilon(1e-4));
    CHECK(pickedAfter.y == doctest::Approx(300.0f).epsilon(1e-4));
    CHECK(framed.distance() == doctest::Approx(depth)); // the zoom at that point stays
}
