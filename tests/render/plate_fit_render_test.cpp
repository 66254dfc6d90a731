// A built plate drawn with its fit, under OSMesa and read back: coloured by its
// gap (red over a groove deeper than the red limit, gold where it lies on the
// bone, grey over a span), the span's hatched strip where the span projects,
// and the screw axes along the holes at their lengths, dimmer inside the bone.
#include <doctest/doctest.h>

#include <cmath>
#include <memory>
#include <string>

#include "planning/pipeline/plate_pipeline.h"
#include "render/display_mesh.h"
#include "render/plate_display.h"
#include "render/render_test_support.h"
#include "support/synthetic_surfaces.h"

using namespace platefit;

namespace {

const glm::ivec2 imageSize{480, 360};

bool isRed(glm::vec3 c) { return c.r > 0.3f && c.r > 2.5f * c.g && c.r > 2.5f * c.b; }
// Titanium grey: cool (blue at least red), unsaturated.
bool isGrey(glm::vec3 c)
{
    return c.r > 0.2f && c.b >= c.r && c.b - c.r < 0.2f && std::abs(c.g - c.r) < 0.1f;
}
bool isCyan(glm::vec3 c) { return c.g > 0.5f && c.b > 0.5f && c.r < 0.5f * c.g; }
bool isBlue(glm::vec3 c) { return c.b > 0.45f && c.b > c.r + 0.25f && c.b > c.g + 0.2f; }

const Catalog& catalog()
{
    static const Catalog builtin = Catalog::builtin().value();
    return builtin;
}

struct Scene {
    std::shared_ptr<const Surface> surface;
    PlateGeometry plate;
    GpuMesh bone;
    GpuMesh shell;
};

// The bone and a plate along +x with its centre at `centre`, built and
// measured through the pipeline, uploaded with its gaps.
void build(Scene& scene, TriMesh mesh, const std::string& article, glm::vec3 centre)
{
    REQUIRE(scene.bone.upload(mesh, facesOf(mesh)).ok());
    auto surface = Surface::build(std::make_shared<const TriMesh>(std::move(mesh)));
    REQUIRE_MESSAGE(surface.ok(), (surface.ok() ? "" : surface.error()));
    scene.surface = std::move(*surface);
    const PlannedPlate planned{article, centre, {1, 0, 0}, {}, BaselineMethod::Walk, 1.0f, true};
    scene.plate = computePlate(*scene.surface, catalog(), planned, true);
    REQUIRE_MESSAGE(scene.plate.problem.empty(), scene.plate.problem);
    REQUIRE(scene.plate.fit);
    const std::vector<float> gaps = shellVertexGaps(*scene.plate.implant, *scene.plate.fit);
    REQUIRE(scene.shell.upload(scene.plate.implant->shell, Faces::ClosedOutward, gaps).ok());
}

// The bone and the plate coloured by its gap (red at 1.5 mm, the catalog's), no inset.
SceneContent plateScene(const Scene& scene)
{
    SceneContent content;
    content.bone = &scene.bone;
    content.showInset = false;
    content.plates = {{&scene.shell, PlateLook::Current, GapScale{1.5f}}};
    return content;
}

// A preset view framed on `part` of a scene as large as `all`.
Camera cameraOn(ViewPreset preset, const Box& all, const Box& part)
{
    const float aspect = static_cast<float>(imageSize.x) / static_cast<float>(imageSize.y);
    Camera camera;
    camera.setPreset(preset);
    camera.frame(all, aspect);
    camera.focus(part, aspect);
    return camera;
}

const Box kPlaneScene{{-50, -50, -10}, {50, 50, 10}};

} // namespace

TEST_CASE("a plate over a groove is red over it and gold where it lies on the bone")
{
    test::SceneHarness harness(imageSize);
    Scene scene;
    // M-4320's long middle bar (its rings at x = +-6) crosses a groove 2 mm wide
    // and 1.8 mm deep, too narrow for the plate's 3 mm bend radius to enter; its
    // floor is within the catalog's hole_max_gap_mm (2 mm), so it is a gap under
    // the bar (a crevice deeper than that would be a span, no bone to measure).
    constexpr float kDepth = 1.8f;
    build(scene, test::grooveMesh(2.0f, kDepth, 100.0f, 0.5f), "M-4320", {0, 0, 0});
    const Implant& implant = *scene.plate.implant;
    const std::vector<float> gaps = shellVertexGaps(implant, *scene.plate.fit);
    REQUIRE(gaps.size() == implant.shell.positions.size());
    // The bar runs straight over the groove: its rings lie flat on the plane
    // either side, and nothing presses the bar between them into it.
    int overGroove = 0;
    for (std::size_t v = 0; v < gaps.size(); ++v) {
        const glm::vec3& p = implant.shell.positions[v];
        if (p.z < 0.5f) {
            continue; // the top face only (the plate is 1 mm thick): what the surgeon sees
        }
        CAPTURE(p);
        if (std::abs(p.x) < 0.45f) {
            CHECK(std::abs(gaps[v] - kDepth) < 0.05f); // from the bar down to the groove's floor
            ++overGroove;
        } else if (std::abs(p.x) > 1.6f) {
            CHECK(std::abs(gaps[v]) < 0.05f); // on the plane
        }
    }
    CHECK(overGroove >= 4);

    const Camera camera = cameraOn(ViewPreset::Axial, kPlaneScene, {{-16, -6, -3}, {16, 6, 3}});
    const auto pixelOf = [&](glm::vec3 world) { return glm::vec2(camera.project(world, imageSize)); };
    SceneContent content = plateScene(scene);
    const test::Image image = harness.render(content, camera);
    test::ImageChecks checks(image, "plate_gap_groove");
    const glm::vec3 overMiddle = image.at(pixelOf({0, 0, 1}));
    checks.check(isRed(overMiddle), "red on the bar over the groove's middle");
    for (const float x : {-2.6f, 2.6f}) {
        checks.check(test::isGold(image.at(pixelOf({x, 0, 1}))) && !isRed(image.at(pixelOf({x, 0, 1}))),
                     "gold on the bar " + std::to_string(x) + " mm beside the groove");
    }
    for (const ImplantRing& ring : implant.rings) {
        const glm::vec3 rim = ring.centre + glm::vec3(0, 1.5f, 1.0f); // across the rim, on top
        checks.check(test::isGold(image.at(pixelOf(rim))),
                     "gold on the ring at x = " + std::to_string(ring.centre.x));
    }

    // The same gap against a limit of 10 mm is under a fifth of the way to red: still gold.
    content.plates[0].gap = GapScale{10.0f};
    const test::Image lenient = harness.render(content, camera);
    test::ImageChecks lenientChecks(lenient, "plate_gap_groove_lenient");
    const glm::vec3 sameSpot = lenient.at(pixelOf({0, 0, 1}));
    lenientChecks.check(test::isGold(sameSpot) && !isRed(sameSpot),
                        "gold over the groove with a 10 mm limit");
    lenientChecks.check(sameSpot.g > overMiddle.g + 0.2f, "greener than at the 1.5 mm limit");

    // Without a scale the plate keeps its plain gold.
    content.plates[0].gap.reset();
    const test::Image plain = harness.render(content, camera);
    test::ImageChecks plainChecks(plain, "plate_gap_groove_plain");
    plainChecks.check(test::isGold(plain.at(pixelOf({0, 0, 1}))),
                      "plain gold over the groove without a scale");
}

TEST_CASE("a plate over a slot is grey where no gap is measured, and the span's strip shows beside it")
{
    test::SceneHarness harness(imageSize);
    Scene scene;
    // The slot |x| < 1.5 under M-4320's long middle bar.
    build(scene, test::slotPlaneMesh(100.0f, 1.5f, 0.5f), "M-4320", {0, 0, 0});
    const float stripWidth = 7.0f;
    const std::vector<SpanStrip> strips = spanStrips(*scene.plate.implant, *scene.plate.fit, stripWidth);
    REQUIRE(strips.size() == 1);
    CHECK(strips[0].from.x == doctest::Approx(-1.5f).epsilon(0.05));
    CHECK(strips[0].to.x == doctest::Approx(1.5f).epsilon(0.05));
    CHECK(std::abs(strips[0].from.z) < 0.05f);
    CHECK(strips[0].normal.z > 0.99f);

    const Camera camera = cameraOn(ViewPreset::Axial, kPlaneScene, {{-16, -6, -3}, {16, 6, 3}});
    const auto at = [&](const test::Image& image, glm::vec3 world) {
        return image.at(glm::vec2(camera.project(world, imageSize)));
    };
    SceneContent content = plateScene(scene);
    content.spans = strips;
    const test::Image image = harness.render(content, camera);
    test::ImageChecks checks(image, "plate_span_strip");
    checks.check(isGrey(at(image, {0, 0, 1})), "grey on the bar over the slot");
    int red = 0;
    for (int y = 0; y < image.height; ++y) {
        for (int x = 0; x < image.width; ++x) {
            red += isRed(image.atPixel(x, y));
        }
    }
    checks.check(red == 0,
                 "no red anywhere: the plate lies flat on the bone (" + std::to_string(red) + " px)");
    checks.check(test::isGold(at(image, {2.8f, 0, 1})), "gold on the bar over the bone");
    // Sample the slot beside the bar, inside the strip (1.2 to 3.3 mm off the
    // path) and outside it (4 to 7 mm off): the strip's lines only inside.
    int inside = 0, outside = 0;
    for (float x = -1.3f; x <= 1.3f; x += 0.1f) {
        for (float y = 1.2f; y <= 7.0f; y += 0.1f) {
            for (const float side : {-1.0f, 1.0f}) {
                const bool cyan = isCyan(at(image, {x, side * y, 0}));
                inside += cyan && y < 3.3f;
                outside += cyan && y > 4.0f;
            }
        }
    }
    checks.check(inside > 20, "the strip's hatching beside the bar (" + std::to_string(inside) + " samples)");
    checks.check(outside == 0, "nothing of it beyond its width (" + std::to_string(outside) + " samples)");
    checks.check(!isCyan(at(image, {-4.0f, 2.0f, 0})) && !isCyan(at(image, {4.0f, 2.0f, 0})),
                 "no strip over the bone beyond the slot");
}

TEST_CASE("screw axes run along the holes to their lengths, dimmer where the bone hides them")
{
    test::SceneHarness harness(imageSize);
    const SceneStyle& style = harness.renderer().style();
    for (const bool slab : {true, false}) {
        CAPTURE(slab);
        Scene scene;
        // A 5 mm slab takes 4 mm screws (the longest of 4-8 mm that stays 0.5 mm
        // inside it); an open sheet has bone to the 20 mm cap: 8 mm screws.
        build(scene,
              slab ? test::gridBoxMesh({-30, -30, -5}, {30, 30, 0}, 1.0f) : test::planeMesh(100.0f, 1.0f),
              "M-4138", {0, 0, 0});
        const float length = slab ? 4.0f : 8.0f;
        const Implant& implant = *scene.plate.implant;
        const std::vector<ScrewAxis> axes = screwAxes(implant, *scene.plate.fit, 1.0f);
        REQUIRE(axes.size() == implant.rings.size());
        for (std::size_t i = 0; i < axes.size(); ++i) {
            CHECK(scene.plate.fit->rings[i].screwMm == length);
            CHECK(axes[i].head.z == doctest::Approx(1.0f).epsilon(0.01));
            CHECK(axes[i].tip.z == doctest::Approx(-length).epsilon(0.01));
            CHECK(std::abs(axes[i].tip.x - implant.rings[i].centre.x) < 0.01f);
        }
        // From the front, level with the plate: the axes are vertical lines.
        const Camera camera = cameraOn(ViewPreset::Coronal, kPlaneScene, {{-14, -2, -10}, {14, 2, 2}});
        SceneContent content = plateScene(scene);
        content.screws = axes;
        const test::Image image = harness.render(content, camera);
        test::ImageChecks checks(image, slab ? "screw_axes_slab" : "screw_axes_sheet");
        const auto at = [&](glm::vec3 world) {
            return image.at(glm::vec2(camera.project(world, imageSize)));
        };
        const glm::vec3 expected = slab ? style.screwHidden : style.screw;
        for (const ScrewAxis& axis : axes) {
            const std::string where = " at x = " + std::to_string(axis.tip.x);
            for (const float depth : {0.25f, 0.5f, 0.75f, 0.95f}) {
                const glm::vec3 c = at({axis.tip.x, 0, -depth * length});
                checks.check(test::near(c, expected, 0.03f),
                             "the axis" + where + " at " + std::to_string(depth * length) + " mm deep");
            }
            const glm::vec3 beyond = at({axis.tip.x, 0, -length - 0.8f});
            checks.check(!isBlue(beyond), "nothing of the axis" + where + " 0.8 mm beyond its tip");
        }
        checks.check(!isBlue(at({0, 0, -0.5f * length})), "no axis between the middle holes");
    }
}
