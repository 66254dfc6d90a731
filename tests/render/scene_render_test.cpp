// The scene drawn under OSMesa and read back: background, bone, plates (current,
// kept, selected), markers over the bone, the centre, the orientation inset, the
// silhouettes of the presets, and picking through a projected pixel.
#include <doctest/doctest.h>

#include <cmath>
#include <memory>
#include <optional>
#include <string>

#include "planning/bone/surface.h"
#include "planning/catalog/catalog.h"
#include "planning/plate/implant.h"
#include "render/display_mesh.h"
#include "render/offscreen_target.h"
#include "render/render_test_support.h"
#include "render/scene_renderer.h"
#include "support/synthetic_surfaces.h"
#include "support/test_meshes.h"

using namespace platefit;

namespace {

// An ellipsoid long in y (anterior-posterior), as a stand-in for a skull.
const glm::vec3 radii{20, 45, 25};
const glm::ivec2 imageSize{480, 360};
const glm::vec3 untouched = test::SceneHarness::untouched;

// The lateral (+x) surface point at (y, z).
glm::vec3 lateralPoint(float y, float z)
{
    const float u = y / radii.y;
    const float v = z / radii.z;
    return {radii.x * std::sqrt(1.0f - u * u - v * v), y, z};
}

// A baseline along +y over the lateral surface at height z, as the planning
// layer would trace it: samples every 0.25 mm of y with their normals and arc
// lengths from y = 0.
Baseline lateralBaseline(float z, float halfLength)
{
    std::vector<BaselineSample> forward{{lateralPoint(0, z), {}, 0.0f}};
    std::vector<BaselineSample> backward;
    for (int side : {1, -1}) {
        std::vector<BaselineSample>& samples = side > 0 ? forward : backward;
        glm::vec3 previous = lateralPoint(0, z);
        float s = 0.0f;
        for (float y = 0.25f; s < halfLength + 1.0f; y += 0.25f) {
            const glm::vec3 p = lateralPoint(static_cast<float>(side) * y, z);
            s += glm::length(p - previous);
            previous = p;
            samples.push_back({p, {}, static_cast<float>(side) * s});
        }
    }
    Baseline baseline;
    baseline.samples.assign(backward.rbegin(), backward.rend());
    baseline.samples.insert(baseline.samples.end(), forward.begin(), forward.end());
    for (BaselineSample& sample : baseline.samples) {
        sample.n = test::ellipsoidNormal(radii, sample.p);
    }
    return baseline;
}

const PlateSpec& sixHolePlate(const Catalog& catalog)
{
    const PlateSpec* plate = catalog.find("M-4322");
    REQUIRE(plate != nullptr);
    return *plate;
}

// The plate built on the lateral surface at height z.
Implant lateralPlate(const Catalog& catalog, const PlateSpec& plate, float z)
{
    Expected<Implant> implant =
        buildImplant(plate, catalog.rings(), lateralBaseline(z, 0.5f * plate.overallLength() + 1.0f));
    REQUIRE_MESSAGE(implant.ok(), (implant.ok() ? "" : implant.error()));
    return std::move(*implant);
}

// Points on the top face of a ring, halfway across its rim on either side of
// the baseline (the middle is the screw hole): toward +z first, then -z.
std::vector<glm::vec3> ringRimPoints(const ImplantRing& ring, const PlateSpec& plate)
{
    const glm::vec3 across = glm::normalize(glm::cross(ring.normal, glm::vec3(0, 1, 0)));
    const float rim = 0.25f * (plate.countersinkDiameter + plate.ringOuterDiameter);
    const glm::vec3 top = ring.centre + plate.thickness * ring.normal;
    return {top + rim * across, top - rim * across};
}

struct Fixture {
    test::SceneHarness harness{imageSize};
    SceneRenderer* renderer = &harness.renderer();
    TriMesh boneMesh = test::ellipsoidMesh(radii);
    GpuMesh bone;
    Catalog catalog = loadCatalog();
    const PlateSpec& plateSpec = sixHolePlate(catalog);
    Implant current = lateralPlate(catalog, plateSpec, 8.0f);
    Implant kept = lateralPlate(catalog, plateSpec, -8.0f);
    GpuMesh currentPlate;
    GpuMesh keptPlate;

    Fixture()
    {
        REQUIRE(bone.upload(boneMesh, facesOf(boneMesh)).ok());
        REQUIRE(currentPlate.upload(current.shell, Faces::ClosedOutward).ok());
        REQUIRE(keptPlate.upload(kept.shell, Faces::ClosedOutward).ok());
    }

    static Catalog loadCatalog()
    {
        Expected<Catalog> builtin = Catalog::builtin();
        REQUIRE_MESSAGE(builtin.ok(), (builtin.ok() ? "" : builtin.error()));
        return std::move(*builtin);
    }

    test::Image render(const SceneContent& content, const Camera& camera, glm::ivec4 viewport)
    {
        return harness.render(content, camera, viewport);
    }
};

Camera presetCamera(ViewPreset preset, glm::ivec2 view)
{
    Camera camera;
    camera.setPreset(preset);
    camera.frame(Box{-radii, radii}, static_cast<float>(view.x) / static_cast<float>(view.y));
    return camera;
}

// Bounding rectangle (width, height) of the pixels that are not background.
glm::vec2 silhouetteSize(const test::Image& image, glm::vec3 background)
{
    glm::ivec2 lo{image.width, image.height};
    glm::ivec2 hi{-1, -1};
    for (int y = 0; y < image.height; ++y) {
        for (int x = 0; x < image.width; ++x) {
            if (!test::near(image.atPixel(x, y), background, 0.02f)) {
                lo = glm::min(lo, glm::ivec2(x, y));
                hi = glm::max(hi, glm::ivec2(x, y));
            }
        }
    }
    return glm::vec2(hi - lo + 1);
}

} // namespace

TEST_CASE("the scene shows bone, plates, markers, centre and inset where they project")
{
    Fixture f;
    // The 3D view beside a 100-pixel controls panel and below a 20-pixel strip.
    const glm::ivec4 viewport{100, 20, 380, 320};
    const glm::ivec2 view{viewport.z, viewport.w};
    const glm::vec2 offset{viewport.x, viewport.y};
    // Close enough that a ring's rim is several pixels wide.
    Camera camera = presetCamera(ViewPreset::Sagittal, view);
    camera.zoom(2.2f);
    const SceneStyle& style = f.renderer->style();

    SceneContent content;
    content.bone = &f.bone;
    content.plates = {{&f.currentPlate, PlateLook::Current}, {&f.keptPlate, PlateLook::Kept}};
    for (float z : {-10.0f, -5.0f, 0.0f, 5.0f, 10.0f}) {
        content.markers.push_back(lateralPoint(-22.0f, z));
    }
    const glm::vec3 hidden = lateralPoint(-22.0f, 0.0f) * glm::vec3(-1, 1, 1); // far side
    content.markers.push_back(hidden);
    content.hoveredMarker = 2;
    content.centre = lateralPoint(0.0f, 8.0f); // the current plate's centre, under its bar

    const test::Image image = f.render(content, camera, viewport);
    test::ImageChecks checks(image, "scene_sagittal");
    const auto pixel = [&](glm::vec3 world) {
        return image.at(glm::vec2(camera.project(world, view)) + offset);
    };

    for (glm::ivec2 corner : {glm::ivec2(101, 21), glm::ivec2(478, 21), glm::ivec2(101, 338)}) {
        checks.check(test::near(image.atPixel(corner.x, corner.y), style.background),
                     "background at the view's corner " + std::to_string(corner.x) + "," +
                         std::to_string(corner.y));
    }
    checks.check(test::near(image.atPixel(478, 338), style.background),
                 "background in the margin beyond the inset");
    checks.check(test::near(image.atPixel(50, 100), untouched), "left of the view is not drawn");
    checks.check(test::near(image.atPixel(300, 5), untouched), "above the view is not drawn");

    for (glm::vec3 surfacePoint : {lateralPoint(10, -18), lateralPoint(-24, 14), lateralPoint(0, 0)}) {
        checks.check(test::isIvory(pixel(surfacePoint)), "bone colour at a surface point");
    }

    REQUIRE(f.current.rings.size() == 6);
    for (std::size_t i = 0; i < f.current.rings.size(); ++i) {
        const std::string ring = "ring " + std::to_string(i);
        const std::vector<glm::vec3> currentRim = ringRimPoints(f.current.rings[i], f.plateSpec);
        const std::vector<glm::vec3> keptRim = ringRimPoints(f.kept.rings[i], f.plateSpec);
        for (std::size_t k = 0; k < currentRim.size(); ++k) {
            const glm::vec3 current = pixel(currentRim[k]);
            const glm::vec3 kept = pixel(keptRim[keptRim.size() - 1 - k]); // the mirror image
            checks.check(test::isGold(current), "gold on " + ring + " of the current plate");
            checks.check(test::isGold(kept), "gold on " + ring + " of the kept plate");
            // The plates are mirror images about z = 0, lit alike: what differs is the look.
            checks.check(current.r + current.g > kept.r + kept.g + 0.2f,
                         "the current plate is brighter than a kept one at " + ring);
        }
        // Through the screw hole, on the ring's axis, the bone shows.
        checks.check(test::isIvory(pixel(f.current.rings[i].centre)), "bone through the hole of " + ring);
    }

    for (int i = 0; i < 5; ++i) {
        const glm::vec3 expected = i == content.hoveredMarker ? style.markerHovered : style.marker;
        checks.check(test::near(pixel(content.markers[static_cast<std::size_t>(i)]), expected, 0.02f),
                     "marker " + std::to_string(i) + " in its colour over the bone");
    }
    checks.check(test::isGreen(pixel(content.markers[0])), "markers are green");
    checks.check(test::isIvory(pixel(hidden)), "a marker behind the bone stays hidden");
    checks.check(test::near(pixel(*content.centre), style.centre, 0.02f), "the centre is marked");

    // The inset: lower-right corner of the view, S up (blue), the posterior
    // direction (+y, green) to the right in this view from the patient's left.
    const int insetSize = std::min(style.insetSize, viewport.w / 3);
    const glm::vec2 insetCentre = offset + glm::vec2(view) - glm::vec2(8.0f + 0.5f * insetSize);
    int changed = 0;
    for (int y = -insetSize / 2; y < insetSize / 2; ++y) {
        for (int x = -insetSize / 2; x < insetSize / 2; ++x) {
            changed += test::near(image.at(insetCentre + glm::vec2(x, y)), style.background) ? 0 : 1;
        }
    }
    checks.check(changed > insetSize * insetSize / 2, "the inset covers its corner");
    const glm::vec3 up = image.at(insetCentre + glm::vec2(0, -0.15f * insetSize));
    checks.check(up.b > up.r + 0.2f && up.b > up.g + 0.1f, "blue S axis up in the inset");
    const glm::vec3 toRight = image.at(insetCentre + glm::vec2(0.15f * insetSize, 0));
    checks.check(toRight.g > toRight.r + 0.2f && toRight.g > toRight.b + 0.2f,
                 "green P axis to the right in the inset");
}

TEST_CASE("a selected kept plate is highlighted")
{
    Fixture f;
    const glm::ivec4 viewport{0, 0, imageSize.x, imageSize.y};
    Camera camera = presetCamera(ViewPreset::Sagittal, imageSize);
    camera.zoom(2.2f);
    SceneContent content;
    content.bone = &f.bone;
    content.plates = {{&f.keptPlate, PlateLook::Kept}};
    const test::Image kept = f.render(content, camera, viewport);
    content.plates = {{&f.keptPlate, PlateLook::Selected}};
    const test::Image selected = f.render(content, camera, viewport);
    test::ImageChecks checks(selected, "scene_selected");
    for (const ImplantRing& ring : f.kept.rings) {
        for (const glm::vec3& rimPoint : ringRimPoints(ring, f.plateSpec)) {
            const glm::vec2 p{camera.project(rimPoint, imageSize)};
            const glm::vec3 a = kept.at(p);
            const glm::vec3 b = selected.at(p);
            checks.check(test::isGold(b), "the selected plate is still gold");
            checks.check(b.r + b.g + b.b > a.r + a.g + a.b + 0.3f, "the selected plate is brighter");
        }
    }
}

TEST_CASE("presets give the silhouettes of a mesh long in y, and the inset turns")
{
    Fixture f;
    const glm::ivec4 viewport{0, 0, imageSize.x, imageSize.y};
    const glm::vec3 background = f.renderer->style().background;
    SceneContent content;
    content.bone = &f.bone;
    content.showInset = false;

    struct Expectation {
        ViewPreset preset;
        const char* name;
        float across; // the ellipsoid's extent left-right in that view, mm
        float upDown;
    };
    glm::vec2 sagittalSize{0};
    glm::vec2 coronalSize{0};
    for (const Expectation& e : {Expectation{ViewPreset::Sagittal, "sagittal", 90, 50},
                                 Expectation{ViewPreset::Coronal, "coronal", 40, 50},
                                 Expectation{ViewPreset::Axial, "axial", 40, 90}}) {
        const Camera camera = presetCamera(e.preset, imageSize);
        const test::Image image = f.render(content, camera, viewport);
        test::ImageChecks checks(image, std::string("silhouette_") + e.name);
        const glm::vec2 size = silhouetteSize(image, background);
        const float ratio = size.x / size.y;
        const float expected = e.across / e.upDown;
        checks.check(std::abs(ratio - expected) < 0.06f * expected,
                     std::string(e.name) + ": width / height " + std::to_string(ratio) + ", expected " +
                         std::to_string(expected));
        if (e.preset == ViewPreset::Sagittal) {
            sagittalSize = size;
        } else if (e.preset == ViewPreset::Coronal) {
            coronalSize = size;
        }
    }
    CHECK(sagittalSize.x > 2.0f * coronalSize.x); // wide from the side, narrow from the front
    CHECK(sagittalSize.y == doctest::Approx(coronalSize.y).epsilon(0.03));

    // Coronal: the patient's left (+x, red L) to the right; axial: anterior
    // (green A) up; seen from the other side the left is on the other side.
    content.showInset = true;
    content.bone = nullptr;
    const SceneStyle& style = f.renderer->style();
    const glm::vec2 insetCentre = glm::vec2(imageSize) - glm::vec2(8.0f + 0.5f * style.insetSize);
    const float step = 0.15f * static_cast<float>(style.insetSize);
    const auto isRed = [](glm::vec3 c) { return c.r > c.g + 0.2f && c.r > c.b + 0.2f; };
    const auto isGreenish = [](glm::vec3 c) { return c.g > c.r + 0.2f && c.g > c.b + 0.2f; };

    Camera camera = presetCamera(ViewPreset::Coronal, imageSize);
    const test::Image coronal = f.render(content, camera, viewport);
    test::ImageChecks coronalChecks(coronal, "inset_coronal");
    coronalChecks.check(isRed(coronal.at(insetCentre + glm::vec2(step, 0))), "coronal: L to the right");
    camera.opposite();
    const test::Image posterior = f.render(content, camera, viewport);
    test::ImageChecks posteriorChecks(posterior, "inset_posterior");
    posteriorChecks.check(isRed(posterior.at(insetCentre + glm::vec2(-step, 0))),
                          "from behind: L to the left");
    camera.setPreset(ViewPreset::Axial);
    const test::Image axial = f.render(content, camera, viewport);
    test::ImageChecks axialChecks(axial, "inset_axial");
    axialChecks.check(isGreenish(axial.at(insetCentre + glm::vec2(0, -step))), "axial: A up");
}

// Height in pixels of the marker discs (fill or outline) over p, up and down.
int markerRunHeight(const test::Image& image, glm::vec2 p, glm::vec3 color)
{
    int height = 0;
    for (int dy = -15; dy <= 15; ++dy) {
        const glm::vec3 c = image.at(p + glm::vec2(0, dy));
        height += test::near(c, color, 0.02f) || test::near(c, 0.3f * color, 0.02f) ? 1 : 0;
    }
    return height;
}

TEST_CASE("markers crowded on screen shrink to a dotted line; spaced ones keep their size")
{
    Fixture f;
    const SceneStyle& style = f.renderer->style();
    const Camera camera = presetCamera(ViewPreset::Sagittal, imageSize); // about 3 px per mm
    SceneContent content;
    content.bone = &f.bone;
    content.showInset = false;
    for (const BaselineSample& sample : lateralBaseline(0.0f, 15.0f).samples) {
        if (std::abs(sample.s - std::round(sample.s)) < 0.01f) {
            content.markers.push_back(sample.p); // one a millimetre, as the UI shows them
        }
    }
    const glm::vec2 middle{camera.project(lateralPoint(0, 0), imageSize)};
    const test::Image crowded = f.render(content, camera, {0, 0, imageSize.x, imageSize.y});
    test::ImageChecks crowdedChecks(crowded, "markers_crowded");
    const int thin = markerRunHeight(crowded, middle, style.marker);
    crowdedChecks.check(thin >= 3 && thin <= 5,
                        "crowded markers are a thin line (" + std::to_string(thin) + " px)");

    content.markers = {lateralPoint(-10, 0), lateralPoint(0, 0), lateralPoint(10, 0)};
    const test::Image spaced = f.render(content, camera, {0, 0, imageSize.x, imageSize.y});
    test::ImageChecks spacedChecks(spaced, "markers_spaced");
    const int full = markerRunHeight(spaced, middle, style.marker);
    spacedChecks.check(full >= static_cast<int>(style.markerDiameter) - 1,
                       "spaced markers keep their size (" + std::to_string(full) + " px)");
}

TEST_CASE("an open surface shows from both sides")
{
    Fixture f;
    GpuMesh plane;
    const TriMesh planeMesh = test::planeMesh(60.0f, 2.0f); // z = 0, normal +Z
    REQUIRE(plane.upload(planeMesh, facesOf(planeMesh)).ok());
    Camera camera;
    camera.setPreset(ViewPreset::Axial);
    camera.frame(Box{{-30, -30, -30}, {30, 30, 30}}, static_cast<float>(imageSize.x) / imageSize.y);
    SceneContent content;
    content.bone = &plane;
    content.showInset = false;
    for (const char* side : {"above", "below"}) {
        const test::Image image = f.render(content, camera, {0, 0, imageSize.x, imageSize.y});
        test::ImageChecks checks(image, std::string("open_plane_") + side);
        checks.check(test::isIvory(image.at(0.5f * glm::vec2(imageSize))),
                     std::string("the plane seen from ") + side);
        camera.opposite();
    }
}

TEST_CASE("the ray through a projected surface point picks that point back")
{
    Fixture f;
    auto surface = Surface::build(std::make_shared<const TriMesh>(f.boneMesh));
    REQUIRE_MESSAGE(surface.ok(), (surface.ok() ? "" : surface.error()));
    const glm::ivec2 view{380, 320};
    Camera camera = presetCamera(ViewPreset::Sagittal, view);
    camera.orbit({190, 160}, {230, 120}, view);
    SceneContent content;
    content.bone = &f.bone;
    const test::Image image = f.render(content, camera, {0, 0, view.x, view.y});
    test::ImageChecks checks(image, "pick");

    int tested = 0;
    for (std::size_t t = 0; t < f.boneMesh.triangles.size() && tested < 12; t += 397) {
        const glm::uvec3 tri = f.boneMesh.triangles[t];
        const glm::vec3 p =
            (f.boneMesh.positions[tri.x] + f.boneMesh.positions[tri.y] + f.boneMesh.positions[tri.z]) / 3.0f;
        const glm::vec3 normal =
            glm::normalize(glm::cross(f.boneMesh.positions[tri.y] - f.boneMesh.positions[tri.x],
                                      f.boneMesh.positions[tri.z] - f.boneMesh.positions[tri.x]));
        if (glm::dot(normal, camera.forward()) > -0.3f) {
            continue; // seen edge-on or from behind: another part of the bone may be first
        }
        const glm::vec2 pixel{camera.project(p, view)};
        const std::optional<SurfaceHit> hit = (*surface)->pick(camera.rayThroughPixel(pixel, view));
        REQUIRE(hit.has_value());
        const float error = glm::length(hit->point - p);
        checks.check(error < 0.1f, "picked back within 0.1 mm (off by " + std::to_string(error) + ")");
        checks.check(test::isIvory(image.at(pixel)), "the picked pixel shows bone");
        ++tested;
    }
    CHECK(tested >= 6);
}
