// Clicks in a gap, in the whole viewer with real X events: on a thick slab
// with a 3 mm gap through it (its front the plane y = 0, facing the coronal
// view; a far wall 60 mm behind it shows through the gap), an Alt+click in the
// gap places the plate's centre in the gap at the front's level, not on the
// wall behind; a fracture line drawn in the gap lies along it at that level, a
// plate placed across it is centred in it; a click where no bone is changes
// nothing and says so. The same on the sample CT with a gap cut through its
// chin: the centre and the line's points land on the chin's front, in the gap,
// not on the skull's base seen 100 mm behind it. Skips without xdotool or Xvfb
// (and the second without the sample).
#include <doctest/doctest.h>

#include <cmath>
#include <string>

#include "mesh/mesh_io.h"
#include "planning/plan/plan.h"
#include "planning/plate/fracture.h"
#include "render/camera.h"
#include "support/sample_chin.h"
#include "support/synthetic_surfaces.h"
#include "support/test_files.h"
#include "viewer_drive.h"
#include "viewer_layout.h"

namespace platefit {
namespace {

constexpr float kHalfGap = 1.5f; // the gap |x| < 1.5, running along z

// The slab of gappedSlabMesh turned so its front faces -y (the coronal view's
// camera): (x, y, z) -> (x, -z, y). The far wall lies at y = 60.
struct CoronalSlab {
    std::filesystem::path file;
    TriMesh mesh;
    Camera camera;

    explicit CoronalSlab(const std::filesystem::path& folder)
        : file(folder / "slab.stl"), mesh(test::gappedSlabMesh(kHalfGap))
    {
        for (glm::vec3& p : mesh.positions) {
            p = {p.x, -p.z, p.y};
        }
        computeVertexNormals(mesh);
        REQUIRE(writeStl(file, mesh).ok());
        camera.setPreset(ViewPreset::Coronal);
        const glm::ivec2 view = test::CoronalBox::view();
        camera.frame(boundingBox(mesh), float(view.x) / float(view.y));
    }
    std::string pixel(glm::vec3 p) const { return test::pixelArguments(test::windowPixel(camera, p)); }
};

// The Fracture tool at 1000x700 (as in viewer_fracture_test).
const std::string toolButton = "265 168";

// In the gap, within 0.5 mm of the front plane y = 0 (the far wall is at y = 60).
void checkInGap(const glm::vec3& p)
{
    CAPTURE(p);
    CHECK(std::abs(p.y) < 0.5f);
    CHECK(std::abs(p.x) < kHalfGap);
}

} // namespace

TEST_CASE("an Alt+click in a gap lands in it at the front's level; a line drawn in it lies along it; a "
          "click on no bone changes nothing")
{
    if (!test::canDriveX()) {
        return;
    }
    auto folder = test::scratchDir("viewer_gap_pick");
    const CoronalSlab slab(folder);
    const std::filesystem::path plan = folder / "slab_plan.json"; // the viewer's default path
    const glm::vec3 clicked{0.2f, 0.0f, 6.0f};
    const std::string line = slab.pixel({0.0f, 0.0f, -14.0f}) + " " + slab.pixel({0.0f, 0.0f, 0.0f}) + " " +
                             slab.pixel({0, 0, 14});
    const glm::vec3 beside{4.5f, 0.0f, 3.0f};   // on the front, 4.5 mm right of the line: within reach
    const glm::vec3 empty{-38.0f, 0.0f, 38.0f}; // beyond the slab and the wall behind it
    const glm::ivec2 emptyPixel = test::windowPixel(slab.camera, empty);
    REQUIRE(emptyPixel.x > test::panelWidth);
    REQUIRE(emptyPixel.y > 0);
    REQUIRE(test::drive("drive_gap_pick.sh", test::quoted(slab.file) + " " + test::driveSize() + " " +
                                                 slab.pixel(clicked) + " " + toolButton + " '" + line + "' " +
                                                 slab.pixel(beside) + " " + test::pixelArguments(emptyPixel) +
                                                 " " + test::quoted(plan) + " " + test::quoted(folder)) == 0);

    auto placed = loadPlan(folder / "placed.json");
    REQUIRE(placed.ok());
    REQUIRE(placed->plates.size() == 1);
    const glm::vec3 centre = placed->plates[0].centre;
    checkInGap(centre);
    CHECK(std::abs(centre.z - clicked.z) < 0.5f);

    auto drawn = loadPlan(folder / "drawn.json");
    REQUIRE(drawn.ok());
    REQUIRE(drawn->fractures.size() == 1);
    REQUIRE(drawn->fractures[0].points.size() == 3);
    for (const glm::vec3& point : drawn->fractures[0].points) {
        checkInGap(point);
    }

    auto across = loadPlan(folder / "across.json");
    REQUIRE(across.ok());
    REQUIRE(across->plates.size() == 1);
    const PlannedPlate& plate = across->plates[0];
    CHECK(plate.across == 0);
    checkInGap(plate.centre);
    CHECK(std::abs(plate.centre.z - beside.z) < 1.0f);
    CHECK(std::abs(plate.direction.x) > 0.99f); // across the gap

    // Nothing under the click: the plan is as it was, and the status line said why.
    auto unchanged = loadPlan(folder / "empty.json");
    REQUIRE(unchanged.ok());
    REQUIRE(unchanged->plates.size() == 1);
    CHECK(unchanged->plates[0].centre == plate.centre);
    CHECK(unchanged->plates[0].direction == plate.direction);
    CHECK(unchanged->fractures.size() == 1);
    const std::string log = test::fileText(folder / "viewer.log");
    CHECK(log.find("no bone there: nothing changed") != std::string::npos);
}

} // namespace platefit

namespace platefit {

TEST_CASE("Alt+clicks in a gap cut through the sample CT's chin land on the chin's front, in the gap")
{
    if (!test::canDriveX()) {
        return;
    }
    const std::optional<test::ChinGap> chin = test::sampleChinGap();
    if (!chin) {
        return;
    }
    auto folder = test::scratchDir("viewer_gap_chin");
    const std::filesystem::path bone = folder / "chin.stl";
    REQUIRE(writeStl(bone, chin->cut).ok());
    Camera camera;
    camera.setPreset(ViewPreset::Coronal);
    const glm::ivec2 view = test::CoronalBox::view();
    camera.frame(boundingBox(chin->cut), float(view.x) / float(view.y));
    const auto pixel = [&](glm::vec3 p) { return test::pixelArguments(test::windowPixel(camera, p)); };
    const std::string line = pixel(chin->line[0]) + " " + pixel(chin->line[1]) + " " + pixel(chin->line[2]);
    const glm::vec3 beside =
        test::chinFront(*chin->whole, 125.0f, 34.0f); // on the chin, 5 mm left of the gap
    const Box bounds = boundingBox(chin->cut);
    const glm::ivec2 empty = test::windowPixel(camera, {bounds.min.x - 15.0f, 0.0f, bounds.min.z + 20.0f});
    REQUIRE(empty.x > test::panelWidth);
    const std::filesystem::path plan = folder / "chin_plan.json";
    REQUIRE(test::drive("drive_gap_pick.sh", test::quoted(bone) + " " + test::driveSize() + " " +
                                                 pixel(chin->line[1]) + " " + toolButton + " '" + line +
                                                 "' " + pixel(beside) + " " + test::pixelArguments(empty) +
                                                 " " + test::quoted(plan) + " " + test::quoted(folder)) == 0);

    // On the chin's front (the uncut surface's), in the gap.
    const auto onFront = [&](const glm::vec3& p) {
        CAPTURE(p);
        CHECK(std::abs(p.x - 120.0f) < chin->halfGap);
        CHECK(std::abs(p.y - test::chinFront(*chin->whole, p.x, p.z).y) < 1.0f);
    };
    auto placed = loadPlan(folder / "placed.json");
    REQUIRE(placed.ok());
    REQUIRE(placed->plates.size() == 1);
    onFront(placed->plates[0].centre);
    CHECK(std::abs(placed->plates[0].centre.z - chin->line[1].z) < 1.5f);

    auto drawn = loadPlan(folder / "drawn.json");
    REQUIRE(drawn.ok());
    REQUIRE(drawn->fractures.size() == 1);
    const std::vector<glm::vec3>& points = drawn->fractures[0].points;
    REQUIRE(points.size() == 3);
    for (const glm::vec3& point : points) {
        onFront(point);
    }
    // As long as the gap down the chin: the uncut chin's line through the same points.
    const Expected<FractureLine> uncut = traceFracture(*chin->whole, points, 10.0f);
    REQUIRE(uncut.ok());
    const float drawnLength = glm::distance(points[0], points[1]) + glm::distance(points[1], points[2]);
    CHECK(drawnLength < uncut->length() + 0.5f);
    CHECK(drawnLength > uncut->length() - 1.5f);

    auto across = loadPlan(folder / "across.json");
    REQUIRE(across.ok());
    REQUIRE(across->plates.size() == 1);
    CHECK(across->plates[0].across == 0);
    onFront(across->plates[0].centre);
    CHECK(std::abs(across->plates[0].direction.x) > 0.95f);
    const std::string log = test::fileText(folder / "viewer.log");
    CHECK(log.find("no bone there: nothing changed") != std::string::npos);
}

} // namespace platefit
