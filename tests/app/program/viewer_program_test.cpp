// The whole program under a virtual display: the viewer opens a plan, renders
// three frames and writes a screenshot; the plates must be there in gold, a run
// with the bone alone must show none, a plan opens framed on its plates, and a
// CT volume opened without a threshold must show its surface while the
// threshold is asked for, framed however far from the origin it lies; the
// Centre on gap key slides a plate onto a slot and the panel shows the plate's
// verdict in its colour before and after.
#include <doctest/doctest.h>

#include <cstdlib>
#include <fstream>
#include <functional>
#include <iterator>
#include <string>

#include <stb_image.h>

#include "mesh/mesh_io.h"
#include "planning/plan/plan.h"
#include "support/pixel_colours.h"
#include "support/synthetic_surfaces.h"
#include "support/synthetic_volumes.h"
#include "support/test_files.h"
#include "viewer_drive.h"
#include "viewer_layout.h"

namespace platefit {
namespace {

constexpr int width = 900;
constexpr int height = 640;
using test::panelWidth;
using test::statusHeight;

int runViewer(const std::string& arguments)
{
    std::string command = std::string(PLATEFIT_XVFB_RUN) + " -a -s '-screen 0 1280x1024x24' '" +
                          PLATEFIT_VIEWER + "' " + arguments + " --frames 3 --size " + std::to_string(width) +
                          "x" + std::to_string(height);
    return std::system(command.c_str());
}

// Pixels of the 3D view (right of the panel, above the status line) of a colour class.
int viewPixels(const std::filesystem::path& png, const std::function<bool(glm::vec3)>& colour)
{
    int w = 0, h = 0, channels = 0;
    unsigned char* pixels = stbi_load(png.string().c_str(), &w, &h, &channels, 3);
    REQUIRE(pixels != nullptr);
    CHECK(w == width);
    CHECK(h == height);
    int count = 0;
    for (int y = 0; y < h - statusHeight; ++y) {
        for (int x = panelWidth + 1; x < w; ++x) {
            const unsigned char* p = pixels + 3 * (y * w + x);
            count += colour(glm::vec3(p[0], p[1], p[2]) / 255.0f) ? 1 : 0;
        }
    }
    stbi_image_free(pixels);
    return count;
}

// The plates' titanium gold (not the ivory bone, the green markers, the red
// centre or the grey background).
int goldPixels(const std::filesystem::path& png)
{
    return viewPixels(png, [](glm::vec3 c) {
        return c.r > 0.35f && c.r - c.b > 0.22f && c.g > 0.45f * c.r && c.g < 0.9f * c.r;
    });
}

// Pixels of the Controls panel of a colour class.
int panelPixels(const std::filesystem::path& png, const std::function<bool(glm::vec3)>& colour)
{
    int w = 0, h = 0, channels = 0;
    unsigned char* pixels = stbi_load(png.string().c_str(), &w, &h, &channels, 3);
    REQUIRE(pixels != nullptr);
    int count = 0;
    for (int y = 0; y < h - statusHeight; ++y) {
        for (int x = 0; x < panelWidth; ++x) {
            const unsigned char* p = pixels + 3 * (y * w + x);
            count += colour(glm::vec3(p[0], p[1], p[2]) / 255.0f) ? 1 : 0;
        }
    }
    stbi_image_free(pixels);
    return count;
}

// The panel's green of a plate that fits (its verdict), and the red of one that does not.
bool isVerdictGreen(glm::vec3 c) { return c.g > 0.7f && c.g - c.r > 0.3f && c.g - c.b > 0.25f; }
bool isVerdictRed(glm::vec3 c) { return c.r > 0.8f && c.r - c.g > 0.45f && c.r - c.b > 0.45f; }

} // namespace

TEST_CASE("the viewer shows a plan's plates in its screenshot")
{
    auto folder = test::scratchDir("viewer_program");
    std::filesystem::path bone = folder / "wave.stl";
    REQUIRE(writeStl(bone, test::sineWaveMesh(4.0f, 60.0f, 100.0f, 1.0f)).ok());

    Plan plan;
    plan.meshPath = bone;
    PlannedPlate kept;
    kept.id = "M-4322";
    kept.centre = {-15.0f, -20.0f, 0.0f};
    kept.kept = true;
    PlannedPlate current;
    current.id = "M-4138";
    current.centre = {15.0f, 20.0f, 0.0f};
    current.direction = {0.0f, 1.0f, 0.0f};
    plan.plates = {kept, current};
    REQUIRE(savePlan(plan, folder / "plan.json").ok());

    std::filesystem::path withPlates = folder / "plates.png";
    REQUIRE(runViewer("'" + (folder / "plan.json").string() + "' --view axial --screenshot '" +
                      withPlates.string() + "'") == 0);
    std::filesystem::path boneOnly = folder / "bone.png";
    REQUIRE(runViewer("'" + bone.string() + "' --view axial --screenshot '" + boneOnly.string() + "'") == 0);

    int plates = goldPixels(withPlates);
    int none = goldPixels(boneOnly);
    INFO("gold pixels with plates: " << plates << ", bone alone: " << none);
    CHECK(plates > 400);
    CHECK(none < 20);
}

TEST_CASE("a plan that opens frames its plates")
{
    auto folder = test::scratchDir("viewer_program_framed");
    std::filesystem::path bone = folder / "wave.stl";
    REQUIRE(writeStl(bone, test::sineWaveMesh(4.0f, 60.0f, 100.0f, 1.0f)).ok());
    Plan plan;
    plan.meshPath = bone;
    PlannedPlate plate;
    plate.id = "M-4138"; // 23 mm on a 100 mm bone
    plate.centre = {30.0f, 25.0f, 0.0f};
    plate.kept = true;
    plan.plates = {plate};
    REQUIRE(savePlan(plan, folder / "plan.json").ok());
    std::filesystem::path png = folder / "framed.png";
    REQUIRE(runViewer("'" + (folder / "plan.json").string() + "' --view axial --screenshot '" + png.string() +
                      "'") == 0);
    // Framed with some bone around it, the plate is drawn at about 10 pixels per
    // mm (23 x 5 mm of gold less its holes); the whole bone in view would give
    // it about 3 pixels per mm, some 1,000 pixels.
    int gold = goldPixels(png);
    INFO("gold pixels: " << gold);
    CHECK(gold > 4000);
}

TEST_CASE("a CT volume opened without a threshold is previewed while the threshold is asked for")
{
    auto folder = test::scratchDir("viewer_program_volume");
    std::filesystem::path ball = folder / "ball.inr";
    test::writeFloatInr(ball, test::sampleVolume({48, 48, 48}, glm::vec3(1.0f), glm::vec3(0.0f),
                                                 glm::mat3(1.0f), test::ballField(glm::vec3(24.0f), 18.0f)));
    std::filesystem::path png = folder / "choice.png";
    std::filesystem::path err = folder / "err.txt";
    REQUIRE(runViewer("'" + ball.string() + "' --screenshot '" + png.string() + "' 2> '" + err.string() +
                      "'") == 0);
    std::ifstream errors(err);
    std::string message((std::istreambuf_iterator<char>(errors)), std::istreambuf_iterator<char>());
    CHECK(message.empty());
    // The ball fills the middle of the view in ivory, below the threshold window.
    int bone = viewPixels(png, test::isIvory);
    INFO("ivory pixels: " << bone);
    CHECK(bone > 20000);
}

TEST_CASE("a CT volume far from the origin, as scanners place them, is framed when its surface appears")
{
    auto folder = test::scratchDir("viewer_program_far_volume");
    const glm::vec3 origin(-120.0f, -250.0f, -900.0f);
    std::filesystem::path ball = folder / "far.inr";
    test::writeFloatInr(ball, test::sampleVolume({48, 48, 48}, glm::vec3(1.0f), origin, glm::mat3(1.0f),
                                                 test::ballField(origin + glm::vec3(24.0f), 18.0f)));
    std::filesystem::path png = folder / "far.png";
    REQUIRE(runViewer("'" + ball.string() + "' --screenshot '" + png.string() + "'") == 0);
    // The ball, 36 mm across, fills the middle of the view: its ivory pixels
    // centred on the view's centre (the threshold window covers only its top).
    int w = 0, h = 0, channels = 0;
    unsigned char* pixels = stbi_load(png.string().c_str(), &w, &h, &channels, 3);
    REQUIRE(pixels != nullptr);
    glm::dvec2 sum(0.0);
    int count = 0;
    for (int y = 0; y < h - statusHeight; ++y) {
        for (int x = panelWidth + 1; x < w; ++x) {
            const unsigned char* p = pixels + 3 * (y * w + x);
            if (test::isIvory(glm::vec3(p[0], p[1], p[2]) / 255.0f)) {
                sum += glm::dvec2(x, y);
                ++count;
            }
        }
    }
    stbi_image_free(pixels);
    INFO("ivory pixels: " << count);
    REQUIRE(count > 20000);
    const glm::dvec2 centroid = sum / double(count);
    const glm::dvec2 viewCentre(0.5 * (panelWidth + w), 0.5 * (h - statusHeight));
    INFO("ivory centroid " << centroid.x << ", " << centroid.y << "; view centre " << viewCentre.x << ", "
                           << viewCentre.y);
    CHECK(std::abs(centroid.x - viewCentre.x) < 40.0);
    CHECK(std::abs(centroid.y - viewCentre.y) < 60.0); // the window hides a little of its top
}

TEST_CASE("a bad file on the viewer's command line fails with a message, not a crash")
{
    auto folder = test::scratchDir("viewer_program_bad");
    test::writeBytes(folder / "broken.stl", "solid nothing\n");
    int status =
        runViewer("'" + (folder / "broken.stl").string() + "' 2> '" + (folder / "err.txt").string() + "'");
    CHECK(status != 0);
    std::ifstream err(folder / "err.txt");
    std::string message((std::istreambuf_iterator<char>(err)), std::istreambuf_iterator<char>());
    INFO("stderr: " << message);
    CHECK(message.find("broken.stl") != std::string::npos); // the message names the file
}

} // namespace platefit

namespace platefit {

TEST_CASE(
    "Centre on gap (G) slides the current plate onto a slot; the panel shows its verdict, red then green")
{
    if (!test::canDriveX()) {
        return;
    }
    auto folder = test::scratchDir("viewer_centre_on_gap");
    std::filesystem::path bone = folder / "slot.stl";
    // A 3 mm slot along y at |x| < 1.5; M-4320 along +x clicked 5 mm beside it
    // has its second hole (x = -1) over the slot: no bone, does not fit.
    REQUIRE(writeStl(bone, test::slotPlaneMesh(100.0f, 1.5f, 0.5f)).ok());
    const std::filesystem::path plan = folder / "slot_plan.json"; // the viewer's default path
    // The FIT section's Centre on gap button at 1000x700 (re-measure it on a
    // screenshot when the panel above it changes).
    const std::string button = "64 339";
    REQUIRE(test::drive("drive_centre_on_gap.sh", test::quoted(bone) + " M-4320 5,0,0 " + test::driveSize() +
                                                      " " + button + " " + test::quoted(plan) + " " +
                                                      test::quoted(folder)) == 0);
    auto before = loadPlan(folder / "before.json");
    auto centred = loadPlan(folder / "centred.json");
    auto undone = loadPlan(folder / "undone.json");
    REQUIRE(before.ok());
    REQUIRE(centred.ok());
    REQUIRE(undone.ok());
    REQUIRE(centred->plates.size() == 1);
    CHECK(before->plates[0].shift == 0.0f);
    // The plate's middle (between its middle holes, 12 mm apart) moves from x = 5 onto the slot's middle.
    CHECK(centred->plates[0].shift == doctest::Approx(-5.0f).epsilon(0.02));
    CHECK(glm::distance(centred->plates[0].centre, before->plates[0].centre) < 1e-4f); // clicked centre stays
    CHECK(undone->plates[0].shift == 0.0f);
    auto clicked = loadPlan(folder / "clicked.json");
    REQUIRE(clicked.ok());
    CHECK(clicked->plates[0].shift == centred->plates[0].shift); // the button does what G does

    // The panel's verdict: red ("does not fit") before, green ("fits") once centred.
    const std::filesystem::path red = folder / "before.png", green = folder / "centred.png";
    REQUIRE(runViewer(test::quoted(folder / "before.json") + " --view axial --screenshot " +
                      test::quoted(red)) == 0);
    REQUIRE(runViewer(test::quoted(folder / "centred.json") + " --view axial --screenshot " +
                      test::quoted(green)) == 0);
    const int redBefore = panelPixels(red, isVerdictRed), greenBefore = panelPixels(red, isVerdictGreen);
    const int greenAfter = panelPixels(green, isVerdictGreen);
    INFO("verdict pixels: red before " << redBefore << ", green before " << greenBefore << ", green after "
                                       << greenAfter);
    CHECK(redBefore > 20);
    CHECK(greenBefore == 0);
    CHECK(greenAfter > 20);
}

} // namespace platefit
