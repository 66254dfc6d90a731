// A mandibular midline fracture on the bundled sample skull, planned in the
// whole viewer under a virtual display with real X events: a fracture line
// drawn down the front of the chin with the Fracture tool (a stray point taken
// back with Backspace, the line ended by a double-click), an Alt+click beside
// it places the plate across it and Add parallel plate the second one; the
// plates are checked against the line's saved points (perpendicular to it, on
// it, 10 mm apart along it), three undos and redos against the plans saved
// between the steps; and the timed scenario (drive_fracture_pair.sh) exports
// the pair. Skips without xdotool, Xvfb or the sample. And a plan's lines are
// drawn red over a box, the one on its hidden back face too.
#include <doctest/doctest.h>

#include <cmath>
#include <cstdlib>
#include <limits>
#include <string>

#include <stb_image.h>

#include "mesh/mesh_io.h"
#include "mesh/mesh_topology.h"
#include "planning/bone/bone.h"
#include "planning/plan/plan.h"
#include "render/camera.h"
#include "support/pixel_colours.h"
#include "support/test_files.h"
#include "viewer_drive.h"
#include "viewer_layout.h"

namespace platefit {
namespace {

using test::degreesBetween;
using test::quoted;

constexpr float sampleIso = 2.9f;
// The panel at 1000x700 (re-measure on a screenshot when the panel above them changes):
// the Fracture tool's button, and Add parallel plate once a plate crosses a line.
const std::string toolButton = "265 168";
const std::string parallelButton = "85 331";
// A text field the line's drawing goes past: the wheel step, under PLACEMENT.
const std::string wheelStepField = "60 193";

// The chin's front on the sample (LPS: the face toward -y, superior +z): the
// midline x = 120 from the lower incisors' roots down to the chin's lower edge.
const glm::vec3 lineTop{120.0f, 45.7f, 42.0f}, lineMiddle{120.0f, 45.4f, 30.0f},
    lineBottom{120.0f, 44.1f, 18.0f};
// 3.5 mm to the patient's left of the line: within reach of it.
const glm::vec3 besideLine{123.5f, 45.5f, 34.0f};
// A point clicked by mistake while drawing (taken back with Backspace): the chin 16 mm to the left.
const glm::vec3 strayPoint{136.0f, 51.0f, 30.0f};

// Where the viewer's coronal view of the sample shows points.
struct SampleView {
    Camera camera;

    SampleView()
    {
        auto bone = loadBone(SurfaceSource{PLATEFIT_SAMPLE_VOLUME, 1.0f, sampleIso});
        REQUIRE(bone.ok());
        camera.setPreset(ViewPreset::Coronal);
        const glm::ivec2 view = test::CoronalBox::view();
        camera.frame(boundingBox(bone->mesh()), float(view.x) / float(view.y));
    }
    std::string pixel(const glm::vec3& p) const { return test::pixelArguments(test::windowPixel(camera, p)); }
    // The line's pixels in the scripts' order: "x y x y x y".
    std::string line() const { return pixel(lineTop) + " " + pixel(lineMiddle) + " " + pixel(lineBottom); }
};

// The point of a polyline (the line's saved points) nearest q: its arc length
// from the first point, its distance from q and the tangent of its segment.
struct OnPolyline {
    float s = 0.0f;
    float distance = std::numeric_limits<float>::infinity();
    glm::vec3 tangent{0.0f};
};

OnPolyline nearestOnPolyline(const std::vector<glm::vec3>& points, const glm::vec3& q)
{
    OnPolyline best;
    float start = 0.0f;
    for (std::size_t i = 0; i + 1 < points.size(); ++i) {
        const glm::vec3 a = points[i], b = points[i + 1];
        const float length = glm::distance(a, b);
        const float t = glm::clamp(glm::dot(q - a, b - a) / (length * length), 0.0f, 1.0f);
        const float distance = glm::distance(q, a + t * (b - a));
        if (distance < best.distance) {
            best = {start + t * length, distance, (b - a) / length};
        }
        start += length;
    }
    return best;
}

// The plate's own centre: its clicked centre slid along its direction by its shift (Centre on gap).
glm::vec3 plateCentre(const PlannedPlate& plate) { return plate.centre + plate.shift * plate.direction; }

bool canRun()
{
    if (!std::filesystem::exists(PLATEFIT_SAMPLE_VOLUME)) {
        MESSAGE("skipped: the sample skull is missing (Debian package libcgal-demo)");
        return false;
    }
    return test::canDriveX();
}

} // namespace

TEST_CASE("a fracture line drawn across the sample's chin: the plate across it and the parallel plate, "
          "perpendicular and on it; three undos and redos")
{
    if (!canRun()) {
        return;
    }
    auto folder = test::scratchDir("viewer_fracture");
    const std::filesystem::path volume = folder / "skull.inr"; // the plans and the autosave go beside it
    std::filesystem::copy_file(PLATEFIT_SAMPLE_VOLUME, volume);
    const std::filesystem::path plan = folder / "skull_plan.json";
    const SampleView view;
    REQUIRE(test::drive("drive_fracture.sh", quoted(volume) + " 2.9 " + test::driveSize() + " " + toolButton +
                                                 " '" + view.line() + "' " + view.pixel(strayPoint) + " " +
                                                 wheelStepField + " " + view.pixel(besideLine) + " " +
                                                 parallelButton + " " + quoted(plan) + " " +
                                                 quoted(folder)) == 0);

    auto drawn = loadPlan(folder / "drawn.json");
    REQUIRE(drawn.ok());
    REQUIRE(drawn->fractures.size() == 1);
    CHECK(drawn->plates.empty());
    const std::vector<glm::vec3>& line = drawn->fractures[0].points;
    REQUIRE(line.size() == 3);
    // The clicks landed on the chin; the stray point is gone, the Enter typed
    // into the wheel step's field did not end the line, the double-click added
    // the last point and ended it.
    CHECK(glm::distance(line[0], lineTop) < 2.0f);
    CHECK(glm::distance(line[1], lineMiddle) < 2.0f);
    CHECK(glm::distance(line[2], lineBottom) < 2.0f);

    auto across = loadPlan(folder / "across.json");
    REQUIRE(across.ok());
    REQUIRE(across->plates.size() == 1);
    const PlannedPlate& first = across->plates[0];
    CHECK(first.across == 0);
    CHECK(across->fractures[0].points == line);
    const OnPolyline firstOn = nearestOnPolyline(line, plateCentre(first));
    INFO("first plate: " << firstOn.distance << " mm from the line, "
                         << degreesBetween(first.direction, firstOn.tangent) << " deg to its tangent");
    CHECK(firstOn.distance < 1.0f);
    CHECK(std::abs(degreesBetween(first.direction, firstOn.tangent) - 90.0f) < 2.0f);

    auto parallel = loadPlan(folder / "parallel.json");
    REQUIRE(parallel.ok());
    REQUIRE(parallel->plates.size() == 2);
    CHECK(parallel->plates[0].kept); // the first plate, kept as it was
    CHECK(glm::distance(parallel->plates[0].centre, first.centre) < 1e-4f);
    const PlannedPlate& second = parallel->plates[1];
    CHECK_FALSE(second.kept);
    CHECK(second.id == first.id);
    CHECK(second.across == 0);
    const OnPolyline secondOn = nearestOnPolyline(line, plateCentre(second));
    INFO("second plate: " << secondOn.distance << " mm from the line, " << secondOn.s - firstOn.s
                          << " mm along it, " << degreesBetween(second.direction, secondOn.tangent)
                          << " deg to its tangent");
    CHECK(secondOn.distance < 1.0f);
    CHECK(secondOn.s - firstOn.s == doctest::Approx(10.0f).epsilon(0.05)); // toward the line's last point
    CHECK(std::abs(degreesBetween(second.direction, secondOn.tangent) - 90.0f) < 2.0f);

    // Undone: the parallel plate, the plate across, the line's end (the plan as
    // drawn; a point would have gone had the end not been a step). Redone: back again.
    CHECK(test::fileText(folder / "undo1.json") == test::fileText(folder / "across.json"));
    CHECK(test::fileText(folder / "undo2.json") == test::fileText(folder / "drawn.json"));
    CHECK(test::fileText(folder / "undo3.json") == test::fileText(folder / "drawn.json"));
    CHECK(test::fileText(folder / "redo1.json") == test::fileText(folder / "drawn.json"));
    CHECK(test::fileText(folder / "redo2.json") == test::fileText(folder / "across.json"));
    CHECK(test::fileText(folder / "redo3.json") == test::fileText(folder / "parallel.json"));
}

TEST_CASE("the timed scenario plans and exports the mandibular pair on the sample skull")
{
    if (!canRun()) {
        return;
    }
    auto folder = test::scratchDir("viewer_fracture_pair");
    const std::filesystem::path volume = folder / "skull.inr";
    std::filesystem::copy_file(PLATEFIT_SAMPLE_VOLUME, volume);
    const std::filesystem::path exported = folder / "skull_plates.stl"; // the viewer's default export
    const SampleView view;
    REQUIRE(test::drive("drive_fracture_pair.sh", quoted(volume) + " 2.9 " + test::driveSize() + " " +
                                                      toolButton + " '" + view.line() + "' " +
                                                      view.pixel(besideLine) + " " + parallelButton + " " +
                                                      quoted(exported) + " " + quoted(folder)) == 0);
    auto plates = loadMesh(exported);
    REQUIRE(plates.ok());
    const ShellCheck shell = checkShell(plates->mesh);
    CHECK(shell.closedOutward());
    CHECK(shell.components == 2); // the two plates of the pair
}

} // namespace platefit

namespace platefit {

TEST_CASE("a plan's fracture lines are drawn red over the bone, a line on its far side too")
{
    auto folder = test::scratchDir("viewer_fracture_drawn");
    const test::CoronalBox box(folder);
    Plan plan;
    plan.meshPath = box.file;
    const glm::vec3 frontFrom{-25, -20, -15}, frontTo{25, -20, 15}; // on the face toward the camera
    const glm::vec3 backFrom{-25, 20, 15}, backTo{25, 20, -15};     // on the face away from it
    plan.fractures = {PlannedFracture{{frontFrom, frontTo}}, PlannedFracture{{backFrom, backTo}}};
    REQUIRE(savePlan(plan, folder / "plan.json").ok());
    const std::filesystem::path png = folder / "lines.png";
    const std::string command = std::string(PLATEFIT_XVFB_RUN) + " -a -s '-screen 0 1280x900x24' '" +
                                PLATEFIT_VIEWER + "' " + quoted(folder / "plan.json") +
                                " --view coronal --size " + test::driveSize() + " --frames 3 --screenshot " +
                                quoted(png);
    REQUIRE(std::system(command.c_str()) == 0);

    int width = 0, height = 0, channels = 0;
    unsigned char* pixels = stbi_load(png.string().c_str(), &width, &height, &channels, 3);
    REQUIRE(pixels != nullptr);
    // Red within 2 pixels of where the view shows p.
    auto redNear = [&](const glm::vec3& p) {
        const glm::ivec2 at = box.pixel(p);
        for (int dy = -2; dy <= 2; ++dy) {
            for (int dx = -2; dx <= 2; ++dx) {
                const int x = at.x + dx, y = at.y + dy;
                const unsigned char* c = pixels + 3 * (y * width + x);
                if (x >= 0 && y >= 0 && x < width && y < height &&
                    test::isRed(glm::vec3(c[0], c[1], c[2]) / 255.0f)) {
                    return true;
                }
            }
        }
        return false;
    };
    for (const float t : {0.25f, 0.5f, 0.75f}) {
        CAPTURE(t);
        CHECK(redNear(glm::mix(frontFrom, frontTo, t)));
        CHECK(redNear(glm::mix(backFrom, backTo, t)));
    }
    CHECK_FALSE(redNear({0.0f, -20.0f, 20.0f})); // the bone beside the lines is not
    stbi_image_free(pixels);
}

} // namespace platefit
