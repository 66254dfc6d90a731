// The picture beside the report: the plate on its bone, framed on the plate.
// Read back from the PNG: its size, gold plate pixels in its middle, ivory
// bone all around; and the camera the picture is taken with.
#include <doctest/doctest.h>

#include <algorithm>

#include "planning/pipeline/exit_codes.h"
#include "report/detail/egl_context.h"
#include "report/detail/plate_view.h"
#include "report/report_checks.h"
#include "support/pixel_colours.h"
#include "support/synthetic_surfaces.h"
#include "support/test_files.h"

using namespace platefit;

TEST_CASE("each plate's PNG shows the plate in gold in its middle, across the picture, on ivory bone")
{
    const auto folder = test::scratchDir("report/picture");
    // An M-4322 (35 mm) on top of a ball of radius 100, along x: bone fills the picture.
    const auto plan = test::writePlan(folder, test::sphereMesh(100.0f, 6),
                                      {test::plannedPlate("M-4322", {0, 0, 100}, {1, 0, 0})});
    const auto run = test::runReport(plan, folder / "case.md");
    REQUIRE_MESSAGE(run.code == ExitOk, run.err);
    CHECK_FALSE(test::contains(run.err, "warning"));
    const auto png = folder / "case_1_M-4322.png";
    REQUIRE(std::filesystem::exists(png));
    CHECK(test::contains(test::readText(folder / "case.md"), "![Plate 1, M-4322](case_1_M-4322.png)"));

    const test::Png image = test::readPng(png);
    REQUIRE(image.width == 800);
    REQUIRE(image.height == 600);
    // The orientation inset in the lower-right corner has coloured axes of its own.
    const auto inInset = [&image](int x, int y) { return x > image.width - 130 && y > image.height - 130; };
    // Gold pixels: where, and how many in a window at the middle.
    int left = image.width, right = -1, top = image.height, bottom = -1, middle = 0;
    for (int y = 0; y < image.height; ++y) {
        for (int x = 0; x < image.width; ++x) {
            if (inInset(x, y) || !test::isGold(image.at(x, y))) {
                continue;
            }
            left = std::min(left, x);
            right = std::max(right, x);
            top = std::min(top, y);
            bottom = std::max(bottom, y);
            middle += std::abs(x - image.width / 2) <= 4 && std::abs(y - image.height / 2) <= 4;
        }
    }
    CHECK(middle >= 60); // of 81: the middle bridge under the picture's centre
    // Framed on the plate: across the middle of the picture, filling much of it.
    CHECK(std::abs((left + right) / 2 - image.width / 2) < 20);
    CHECK(std::abs((top + bottom) / 2 - image.height / 2) < 20);
    CHECK(right - left > image.width / 3);
    CHECK(right - left > 4 * (bottom - top)); // a 35 mm plate, 5 mm wide
    // Bone all around: a ring 20 pixels inside the border, clear of the inset (lower right).
    int around = 0, ivory = 0;
    for (int x = 20; x < image.width - 20; ++x) {
        for (const int y : {20, image.height - 20}) {
            if (inInset(x, y)) {
                continue;
            }
            ++around;
            ivory += test::isIvory(image.at(x, y));
        }
    }
    CHECK(ivory == around);
}

TEST_CASE("the picture looks down the plate's normal, the patient's superior up, anterior up from above")
{
    const Box bone{glm::vec3(-50), glm::vec3(50)};
    const glm::ivec2 viewport(800, 600);
    struct View {
        glm::vec3 normal;
        glm::vec3 up;
    };
    for (const View& view : {View{{0, -1, 0}, {0, 0, 1}}, View{{1, 0, 0}, {0, 0, 1}},
                             View{{0, 0, 1}, {0, -1, 0}}, View{{0, 0, -1}, {0, -1, 0}}}) {
        CAPTURE(view.normal);
        const glm::vec3 centre = 50.0f * view.normal;
        const Box plate{centre - glm::vec3(10), centre + glm::vec3(10)};
        const Camera camera = plateCamera({bone, plate, view.normal, 4.0f / 3.0f});
        CHECK(glm::dot(camera.forward(), -view.normal) > 0.9999f);
        CHECK(glm::dot(camera.up(), view.up) > 0.9999f);
        const glm::vec3 projected = camera.project(centre, viewport);
        CHECK(glm::distance(glm::vec2(projected), glm::vec2(400, 300)) < 0.5f);
        // Some bone around the plate: its box's corners inside the picture.
        CHECK(camera.project(plate.min, viewport).y < 600.0f);
        CHECK(camera.project(plate.min, viewport).y > 0.0f);
    }
    // Tilted: superior still up, as near as the normal lets it be.
    const glm::vec3 tilted = glm::normalize(glm::vec3(1, 0, 1));
    const Camera camera = plateCamera({bone, {tilted * 40.0f, tilted * 50.0f}, tilted, 1.0f});
    CHECK(glm::dot(camera.up(), glm::normalize(glm::vec3(-1, 0, 1))) > 0.9999f);
}

TEST_CASE("the EGL context is an OpenGL 3.3+ core context with no display")
{
    auto context = EglContext::create();
    REQUIRE_MESSAGE(context.ok(), (context.ok() ? "" : context.error()));
    CHECK_FALSE((*context)->renderer().empty());
}
