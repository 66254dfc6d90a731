// The bone's fragments as the scene draws them, read back: the mirror plane a
// translucent square (blended over the bone behind it, hidden by the bone in
// front of it, nothing drawn beside it), and the selected fragment tinted.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>

#include "render/display_mesh.h"
#include "render/fragment_display.h"
#include "render/gpu_mesh.h"
#include "render/render_test_support.h"
#include "render/scene_renderer.h"

using namespace platefit;

namespace {

const glm::vec3 radii{20, 45, 25};
const glm::ivec2 imageSize{320, 240};
constexpr float tolerance = 3.0f / 255.0f;
constexpr float edgeMargin = 3.0f; // pixels kept clear of the square's edges (its outline, smoothing)

// Looking along -x at the ellipsoid, z up: a plane x = const is seen face-on.
Camera sagittalCamera()
{
    Camera camera;
    camera.setPreset(ViewPreset::Sagittal);
    camera.frame(Box{-radii, radii}, float(imageSize.x) / float(imageSize.y));
    return camera;
}

// Where a pixel lies against the projected square: well inside, well outside, or near its edge.
enum class Side { Inside, Outside, Edge };
Side sideOf(glm::vec2 pixel, glm::vec2 lo, glm::vec2 hi)
{
    const glm::vec2 centre = pixel + glm::vec2(0.5f);
    const bool inner = glm::all(glm::greaterThan(centre, lo + edgeMargin)) &&
                       glm::all(glm::lessThan(centre, hi - edgeMargin));
    const bool outer = glm::any(glm::lessThan(centre, lo - edgeMargin)) ||
                       glm::any(glm::greaterThan(centre, hi + edgeMargin));
    return inner ? Side::Inside : (outer ? Side::Outside : Side::Edge);
}

// A pixel at the bone's outline (it or a neighbour background, not both):
// multisampling mixes the bone and what is behind it there.
bool atOutline(const test::Image& image, int x, int y, glm::vec3 background)
{
    const bool bone = !test::near(image.atPixel(x, y), background, 0.02f);
    for (int dy = -1; dy <= 1; ++dy) {
        for (int dx = -1; dx <= 1; ++dx) {
            const int nx = std::clamp(x + dx, 0, image.width - 1);
            const int ny = std::clamp(y + dy, 0, image.height - 1);
            if (bone == test::near(image.atPixel(nx, ny), background, 0.02f)) {
                return true;
            }
        }
    }
    return false;
}

struct PlaneCounts {
    int inside = 0, insideBone = 0, outside = 0;
    int wrongInside = 0, wrongOutside = 0;
};

// Draws the scene without and with the plane x = planeX (its square from
// `box`), and compares each pixel with what blending the plane's colour over
// the plain image gives: over all of it when the plane is in front of the
// bone; over the background only when it is behind.
PlaneCounts comparePlane(test::SceneHarness& harness, const GpuMesh& bone, float planeX, const Box& box,
                         bool inFront)
{
    const Camera camera = sagittalCamera();
    SceneContent content;
    content.bone = &bone;
    content.showInset = false;
    const test::Image plain = harness.render(content, camera);
    const MirrorPlane plane{{planeX, 0.0, 0.0}, {1.0, 0.0, 0.0}};
    const std::array<glm::vec3, 4> square = mirrorPlaneQuad(plane, box);
    content.mirrorPlane = square;
    const test::Image drawn = harness.render(content, camera);
    test::ImageChecks checks(drawn, inFront ? "mirror_plane_in_front" : "mirror_plane_behind");

    // The square is parallel to the image: its corners' pixels bound it.
    glm::vec2 lo(1e9f), hi(-1e9f);
    for (const glm::vec3& corner : square) {
        const glm::vec2 p(camera.project(corner, imageSize));
        lo = glm::min(lo, p);
        hi = glm::max(hi, p);
    }
    const SceneStyle& style = harness.renderer().style();
    const float a = style.mirrorPlaneOpacity;
    PlaneCounts counts;
    for (int y = 0; y < imageSize.y; ++y) {
        for (int x = 0; x < imageSize.x; ++x) {
            const glm::vec3 before = plain.atPixel(x, y);
            const glm::vec3 after = drawn.atPixel(x, y);
            const bool bonePixel = !test::near(before, style.background, 0.02f);
            if (atOutline(plain, x, y, style.background)) {
                continue;
            }
            switch (sideOf({x, y}, lo, hi)) {
            case Side::Inside: {
                ++counts.inside;
                counts.insideBone += bonePixel ? 1 : 0;
                const bool blended = inFront || !bonePixel;
                const glm::vec3 expected = blended ? (1.0f - a) * before + a * style.mirrorPlane : before;
                counts.wrongInside += test::near(after, expected, tolerance) ? 0 : 1;
                break;
            }
            case Side::Outside:
                ++counts.outside;
                counts.wrongOutside += test::near(after, before, tolerance) ? 0 : 1;
                break;
            case Side::Edge: break;
            }
        }
    }
    checks.check(counts.wrongInside == 0,
                 std::to_string(counts.wrongInside) + " pixels in the square not blended");
    checks.check(counts.wrongOutside == 0, std::to_string(counts.wrongOutside) + " pixels beside it changed");
    return counts;
}

} // namespace

TEST_CASE("the mirror plane is a translucent square: over the bone in front of it, hidden behind it")
{
    test::SceneHarness harness(imageSize);
    GpuMesh bone;
    const TriMesh ellipsoid = test::ellipsoidMesh(radii);
    REQUIRE(bone.upload(ellipsoid, facesOf(ellipsoid)));
    // A square 57 mm wide (the diagonal of this box): narrower than the
    // ellipsoid's 90 mm in y, wider than its 50 mm in z, so bone and
    // background are both in it and beside it.
    const Box box{{-10, -25, -10}, {10, 25, 10}};
    const float half = 0.5f * box.diagonal();
    REQUIRE(half < radii.y);
    REQUIRE(half > radii.z);

    SUBCASE("in front of the bone (x = 25, the eye at +x)")
    {
        const PlaneCounts counts = comparePlane(harness, bone, radii.x + 5.0f, box, true);
        CHECK(counts.inside > 1000);
        CHECK(counts.insideBone > counts.inside / 2);
        CHECK(counts.inside - counts.insideBone > 100);
        CHECK(counts.outside > 1000);
    }
    SUBCASE("behind the bone (x = -25): only the background beside the bone shows it")
    {
        const PlaneCounts counts = comparePlane(harness, bone, -radii.x - 5.0f, box, false);
        CHECK(counts.insideBone > counts.inside / 2);
        CHECK(counts.inside - counts.insideBone > 100);
    }
}

TEST_CASE("the selected fragment is drawn over the bone in its tint, the rest of the bone as it was")
{
    test::SceneHarness harness(imageSize);
    const Camera camera = sagittalCamera();
    const TriMesh ellipsoid = test::ellipsoidMesh(radii);
    GpuMesh bone;
    REQUIRE(bone.upload(ellipsoid, facesOf(ellipsoid)));
    // The fragment: the ellipsoid's triangles whose centroid has y > 0, its half toward +y.
    TriMesh piece = ellipsoid;
    piece.triangles.clear();
    for (const glm::uvec3& t : ellipsoid.triangles) {
        const glm::vec3 c =
            (ellipsoid.positions[t.x] + ellipsoid.positions[t.y] + ellipsoid.positions[t.z]) / 3.0f;
        if (c.y > 0.0f) {
            piece.triangles.push_back(t);
        }
    }
    GpuMesh selected;
    REQUIRE(selected.upload(piece, Faces::TwoSided));

    SceneContent content;
    content.bone = &bone;
    content.showInset = false;
    const test::Image plain = harness.render(content, camera);
    content.selectedFragment = &selected;
    const test::Image tinted = harness.render(content, camera);
    test::ImageChecks checks(tinted, "selected_fragment");

    const SceneStyle& style = harness.renderer().style();
    const float tintRatio = style.fragmentSelected.b / style.fragmentSelected.r; // > 1: bluer than the bone
    REQUIRE(tintRatio > 1.1f);
    int onPiece = 0, tintedOnPiece = 0, onRest = 0, changedOnRest = 0;
    for (int y = 0; y < imageSize.y; ++y) {
        for (int x = 0; x < imageSize.x; ++x) {
            const glm::vec3 before = plain.atPixel(x, y);
            if (test::near(before, style.background, 0.02f)) {
                continue;
            }
            const Ray ray = camera.rayThroughPixel(glm::vec2(x, y) + 0.5f, imageSize);
            // The nearest crossing of the ellipsoid along the ray (unit sphere after scaling).
            const glm::vec3 o = ray.origin / radii;
            const glm::vec3 d = ray.direction / radii;
            const float qa = glm::dot(d, d), qb = 2.0f * glm::dot(o, d), qc = glm::dot(o, o) - 1.0f;
            const float disc = qb * qb - 4.0f * qa * qc;
            if (disc <= 0.0f) {
                continue;
            }
            const glm::vec3 hit = ray.origin + ((-qb - std::sqrt(disc)) / (2.0f * qa)) * ray.direction;
            if (std::abs(hit.y) < 3.0f) {
                continue; // the seam, where triangles of both halves meet
            }
            const glm::vec3 after = tinted.atPixel(x, y);
            if (hit.y > 0.0f) {
                ++onPiece;
                // The bone's shading at that pixel, in the tint's colour.
                tintedOnPiece += after.b > after.r * 1.05f && before.b < before.r ? 1 : 0;
            } else {
                ++onRest;
                changedOnRest += test::near(after, before, tolerance) ? 0 : 1;
            }
        }
    }
    CHECK(onPiece > 1000);
    CHECK(onRest > 1000);
    checks.check(tintedOnPiece > onPiece * 98 / 100, std::to_string(onPiece - tintedOnPiece) + " of " +
                                                         std::to_string(onPiece) +
                                                         " fragment pixels not tinted");
    checks.check(changedOnRest == 0, std::to_string(changedOnRest) + " pixels of the rest changed");
}

TEST_CASE(
    "the mirrored bone is a translucent ghost where it stands out of the bone, none where it lies on it")
{
    test::SceneHarness harness(imageSize);
    const Camera camera = sagittalCamera();
    const TriMesh ellipsoid = test::ellipsoidMesh(radii);
    GpuMesh bone;
    REQUIRE(bone.upload(ellipsoid, facesOf(ellipsoid)));
    SceneContent content;
    content.bone = &bone;
    content.showInset = false;
    const test::Image plain = harness.render(content, camera);
    const SceneStyle style = harness.renderer().style();

    SUBCASE("on the bone (a symmetric bone's mirror image): the bone as it was")
    {
        content.ghost = &bone;
        const test::Image drawn = harness.render(content, camera);
        test::ImageChecks checks(drawn, "ghost_on_bone");
        int changed = 0;
        for (int y = 0; y < imageSize.y; ++y) {
            for (int x = 0; x < imageSize.x; ++x) {
                changed += test::near(drawn.atPixel(x, y), plain.atPixel(x, y), tolerance) ? 0 : 1;
            }
        }
        checks.check(changed == 0, std::to_string(changed) + " pixels changed");
    }
    SUBCASE("shifted 30 mm along y: over the background, the ghost's colour at its opacity")
    {
        TriMesh shifted = ellipsoid;
        for (glm::vec3& p : shifted.positions) {
            p.y += 30.0f;
        }
        GpuMesh ghost;
        REQUIRE(ghost.upload(shifted, facesOf(shifted)));
        content.ghost = &ghost;
        const test::Image drawn = harness.render(content, camera);
        SceneStyle opaque = style;
        opaque.ghostOpacity = 1.0f;
        harness.renderer().setStyle(opaque);
        const test::Image solid = harness.render(content, camera);
        harness.renderer().setStyle(style);
        test::ImageChecks checks(drawn, "ghost_shifted");
        const float a = style.ghostOpacity;
        int overBackground = 0, wrong = 0;
        for (int y = 0; y < imageSize.y; ++y) {
            for (int x = 0; x < imageSize.x; ++x) {
                if (atOutline(plain, x, y, style.background) || atOutline(solid, x, y, style.background) ||
                    !test::near(plain.atPixel(x, y), style.background, 0.02f) ||
                    test::near(solid.atPixel(x, y), style.background, 0.02f)) {
                    continue; // only where the ghost alone covers the background
                }
                ++overBackground;
                const glm::vec3 expected = (1.0f - a) * style.background + a * solid.atPixel(x, y);
                wrong += test::near(drawn.atPixel(x, y), expected, tolerance) ? 0 : 1;
            }
        }
        CHECK(overBackground > 1000);
        checks.check(wrong == 0, std::to_string(wrong) + " of its pixels over the background not blended");
    }
}
