// The GL building blocks under OSMesa: offscreen targets read back top row
// first (with and without multisampling), GPU meshes upload and move, PNGs
// written come back as the same pixels.
#include <doctest/doctest.h>

#include <filesystem>

#include <stb/stb_image.h>

#include "render/display_mesh.h"
#include "render/gpu_mesh.h"
#include "render/offscreen_target.h"
#include "render/png_writer.h"
#include "render/render_test_support.h"
#include "support/synthetic_surfaces.h"
#include "support/test_meshes.h"

using namespace platefit;

TEST_CASE("an offscreen target reads back RGBA top row first")
{
    test::OsMesaContext context;
    REQUIRE_MESSAGE(context.ok(), context.problem());
    for (int samples : {0, 4}) {
        CAPTURE(samples);
        auto target = OffscreenTarget::create({64, 32}, samples);
        REQUIRE_MESSAGE(target.ok(), (target.ok() ? "" : target.error()));
        CHECK(target->size() == glm::ivec2(64, 32));
        if (samples == 4) {
            CHECK(target->samples() > 1); // llvmpipe offers multisampling
        }
        target->bind();
        glClearColor(0.0f, 0.0f, 1.0f, 1.0f);
        glClear(GL_COLOR_BUFFER_BIT);
        // Red over the top quarter of the image (GL counts rows from the bottom).
        glEnable(GL_SCISSOR_TEST);
        glScissor(0, 24, 64, 8);
        glClearColor(1.0f, 0.0f, 0.0f, 1.0f);
        glClear(GL_COLOR_BUFFER_BIT);
        glDisable(GL_SCISSOR_TEST);

        const test::Image image{64, 32, target->readPixels()};
        REQUIRE(image.rgba.size() == 64u * 32u * 4u);
        CHECK(test::near(image.atPixel(10, 0), {1, 0, 0}));
        CHECK(test::near(image.atPixel(10, 7), {1, 0, 0}));
        CHECK(test::near(image.atPixel(10, 8), {0, 0, 1}));
        CHECK(test::near(image.atPixel(63, 31), {0, 0, 1}));
        CHECK(image.rgba[3] == 255);
        OffscreenTarget::bindDefault();
    }
    CHECK_FALSE(OffscreenTarget::create({0, 10}).ok());
}

TEST_CASE("a GPU mesh uploads, counts its triangles and moves")
{
    test::OsMesaContext context;
    REQUIRE_MESSAGE(context.ok(), context.problem());
    GpuMesh mesh;
    CHECK(mesh.empty());
    const TriMesh box = test::boxMesh({-1, -2, -3}, {1, 2, 3});
    REQUIRE(mesh.upload(box, Faces::ClosedOutward).ok()); // no normals: they are computed
    CHECK(mesh.triangleCount() == 12);
    CHECK(mesh.bounds().max == glm::vec3(1, 2, 3));
    CHECK(mesh.closedOutward());
    GpuMesh moved = std::move(mesh);
    CHECK(moved.triangleCount() == 12);
    CHECK(mesh.empty()); // NOLINT(bugprone-use-after-move): a moved-from mesh is empty
    CHECK(glGetError() == GL_NO_ERROR);
    GpuMesh twoSided;
    REQUIRE(twoSided.upload(box, Faces::TwoSided).ok()); // as it is told: nothing is culled
    CHECK_FALSE(twoSided.closedOutward());
}

TEST_CASE("only a closed, outward shell may have its back faces culled")
{
    const TriMesh box = test::boxMesh({-1, -2, -3}, {1, 2, 3});
    CHECK(facesOf(box) == Faces::ClosedOutward);
    // Open, or turned inside out: nothing may be culled.
    CHECK(facesOf(test::planeMesh(10.0f, 1.0f)) == Faces::TwoSided);
    TriMesh insideOut = box;
    for (glm::uvec3& t : insideOut.triangles) {
        std::swap(t.y, t.z);
    }
    CHECK(facesOf(insideOut) == Faces::TwoSided);
}

TEST_CASE("writePng writes the pixels it is given and reports bad input")
{
    const std::filesystem::path folder = std::filesystem::path(PLATEFIT_TEST_OUTPUT_DIR);
    std::filesystem::create_directories(folder);
    const std::filesystem::path path = folder / "png_writer_test.png";
    const std::vector<std::uint8_t> rgba{255, 0,  0,  255, 0, 255, 0, 255, 0,   0,   255, 255,
                                         10,  20, 30, 255, 1, 2,   3, 255, 200, 100, 50,  255};
    REQUIRE(writePng(path, 3, 2, rgba).ok());
    int width = 0;
    int height = 0;
    int channels = 0;
    stbi_uc* read = stbi_load(path.string().c_str(), &width, &height, &channels, 4);
    REQUIRE(read != nullptr);
    CHECK(width == 3);
    CHECK(height == 2);
    CHECK(std::vector<std::uint8_t>(read, read + rgba.size()) == rgba);
    stbi_image_free(read);

    const Status wrongSize = writePng(path, 4, 2, rgba);
    REQUIRE_FALSE(wrongSize.ok());
    CHECK(wrongSize.error().find("4 x 2") != std::string::npos);
    CHECK_FALSE(writePng(folder / "no such folder" / "x.png", 3, 2, rgba).ok());
}
