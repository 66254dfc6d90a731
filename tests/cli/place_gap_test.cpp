// `platefit place` with points typed in a gap: on a thick slab with a 3 mm
// through-gap (|x| < 1.5, its front z = 0) and a far wall 60 mm behind it,
// --center, --fracture and --across snap into the gap at the front's level,
// never onto the far wall or down the gap's walls; the plate is built across
// the gap from there; a point too far from any bone still fails with exit 4.
// On the sample CT with a gap cut through its chin, a fracture line typed in
// the gap lies on the chin's front and is as long as the gap down the chin.
#include <doctest/doctest.h>

#include <cmath>

#include <nlohmann/json.hpp>

#include "cli/cli.h"
#include "cli_runner.h"
#include "planning/plan/plan.h"
#include "planning/plate/fracture.h"
#include "support/sample_chin.h"
#include "support/synthetic_surfaces.h"

using namespace platefit;
using test::contains;
using test::runPlatefit;
using test::vec3Of;

namespace {

constexpr float kHalfGap = 1.5f;

nlohmann::json placed(const std::vector<std::string>& words)
{
    const auto run = runPlatefit(words);
    REQUIRE_MESSAGE(run.code == ExitOk, run.err);
    return nlohmann::json::parse(run.out);
}

std::string numbers(const glm::vec3& p)
{
    return std::to_string(p.x) + "," + std::to_string(p.y) + "," + std::to_string(p.z);
}

std::string slabFile(const std::string& name)
{
    const auto folder = test::cliFolder(name);
    return test::writeMeshFile(test::gappedSlabMesh(kHalfGap), folder / "slab.stl");
}

// In the gap, within 0.5 mm of the front plane (the far wall is at z = -60).
void checkInGap(const glm::vec3& p)
{
    CAPTURE(p);
    CHECK(std::abs(p.z) < 0.5f);
    CHECK(std::abs(p.x) < kHalfGap);
}

// Every ring on the front beside the gap.
void checkRingsOnFront(const nlohmann::json& report)
{
    REQUIRE(report["rings"].is_array());
    for (const auto& ring : report["rings"]) {
        const glm::vec3 centre = vec3Of(ring["center"]);
        CAPTURE(centre);
        CHECK(std::abs(centre.z) < 0.05f);
        CHECK(std::abs(centre.x) > kHalfGap);
    }
}

} // namespace

TEST_CASE("place --center in the slab's gap: the centre is at the front's level in the gap, the plate "
          "across it")
{
    const std::string mesh = slabFile("place_gap_center");
    // At the front's level, 1 mm above it, and 3 mm down between the walls.
    for (const std::string centre : {"0.2,3,0", "-0.4,-6,1", "0.5,8,-3"}) {
        CAPTURE(centre);
        const nlohmann::json report =
            placed({"place", "--mesh", mesh, "--plate", "M-4320", "--center", centre, "--json", "-"});
        checkInGap(vec3Of(report["center"]));
        checkRingsOnFront(report);
        CHECK(report.at("spans").size() == 1);
    }
    // Beside the gap on the bone, as it always was: the nearest point of the front.
    const nlohmann::json beside =
        placed({"place", "--mesh", mesh, "--plate", "M-4138", "--center", "6,3,1", "--json", "-"});
    CHECK(glm::distance(vec3Of(beside["center"]), glm::vec3(6, 3, 0)) < 1e-4f);
    // Far above everything: no surface within reach, exit 4.
    const auto far = runPlatefit({"place", "--mesh", mesh, "--plate", "M-4138", "--center", "0,0,40"});
    CHECK(far.code == ExitPlacementFailed);
    CHECK(contains(far.err, "no surface within"));
}

TEST_CASE("place --fracture and --across in the slab's gap: the line along the gap's middle at the front, "
          "as long as the gap; the plate across it centred on it")
{
    const std::string mesh = slabFile("place_gap_fracture");
    const std::string line = "0.3,-12,0:-0.2,0,1:0.1,12,-1";
    const auto folder = std::filesystem::path(mesh).parent_path();
    const nlohmann::json recorded =
        placed({"place", "--mesh", mesh, "--plate", "M-4138", "--center", "8,0,0", "--fracture", line,
                "--json", "-", "--save-plan", (folder / "plan.json").string()});
    CHECK(recorded["fracture"]["warnings"].empty());
    // Three points 12 mm apart along the gap: 24 mm, and no detour into the bone.
    CHECK(recorded["fracture"]["length_mm"].get<float>() == doctest::Approx(24.0f).epsilon(0.005));
    const auto plan = loadPlan(folder / "plan.json");
    REQUIRE(plan.ok());
    REQUIRE(plan->fractures.size() == 1);
    REQUIRE(plan->fractures[0].points.size() == 3);
    for (const glm::vec3& point : plan->fractures[0].points) {
        checkInGap(point);
    }

    const nlohmann::json across = placed(
        {"place", "--mesh", mesh, "--plate", "M-4320", "--across", line, "--center", "4,3,0", "--json", "-"});
    const glm::vec3 centre = vec3Of(across["center"]);
    checkInGap(centre);
    CHECK(std::abs(centre.y - 3.0f) < 0.5f);
    CHECK(std::abs(vec3Of(across["direction"]).x) > 0.99f);
    checkRingsOnFront(across);
    CHECK(across["fit"]["holes_per_side"] == nlohmann::json::array({2, 2}));
}

TEST_CASE("place --fracture and --across in a gap cut through the sample CT's chin: the line on the chin's "
          "front, as long as the gap down the chin")
{
    const std::optional<test::ChinGap> chin = test::sampleChinGap();
    if (!chin) {
        return;
    }
    const auto folder = test::cliFolder("place_gap_chin");
    const std::string mesh = test::writeMeshFile(chin->cut, folder / "chin.stl");
    // Through the gap a ray from the face meets only the skull's base, over 90 mm behind the chin.
    const auto cut = Surface::build(std::make_shared<const TriMesh>(chin->cut));
    REQUIRE(cut.ok());
    const auto behind = (*cut)->pick({chin->line[1] - glm::vec3(0, 50, 0), {0, 1, 0}});
    REQUIRE(behind);
    CHECK(behind->point.y > chin->line[1].y + 90.0f);
    // The points typed 1.5 mm in front of the chin, in the gap; the uncut chin's line along them.
    std::string line;
    for (const glm::vec3& p : chin->line) {
        line += (line.empty() ? "" : ":") + numbers(p - glm::vec3(0.0f, 1.5f, 0.0f));
    }
    const Expected<FractureLine> uncut =
        traceFracture(*chin->whole, {chin->line.begin(), chin->line.end()}, 10.0f);
    REQUIRE(uncut.ok());
    INFO("the gap is " << 2.0f * chin->halfGap << " mm wide; down the uncut chin the line is "
                       << uncut->length() << " mm");

    const nlohmann::json recorded =
        placed({"place", "--mesh", mesh, "--plate", "M-4138", "--center", numbers(chin->line[1]),
                "--fracture", line, "--json", "-", "--save-plan", (folder / "plan.json").string()});
    CHECK(recorded["fracture"]["warnings"].empty());
    const float length = recorded["fracture"]["length_mm"].get<float>();
    CHECK(length < uncut->length() + 0.5f);
    CHECK(length > uncut->length() - 1.0f);
    const auto plan = loadPlan(folder / "plan.json");
    REQUIRE(plan.ok());
    REQUIRE(plan->fractures.size() == 1);
    REQUIRE(plan->fractures[0].points.size() == 3);
    for (const glm::vec3& point : plan->fractures[0].points) {
        const glm::vec3 front = test::chinFront(*chin->whole, point.x, point.z);
        CAPTURE(point);
        CAPTURE(front);
        CHECK(std::abs(point.x - 120.0f) < chin->halfGap);
        CHECK(std::abs(point.y - front.y) < 1.0f); // on the chin's front, not behind it
    }

    // Across the line at its middle: the plate's centre in the gap on the front, two screws a side.
    const nlohmann::json across = placed({"place", "--mesh", mesh, "--plate", "M-4138", "--across", line,
                                          "--center", numbers(chin->line[1]), "--json", "-"});
    const glm::vec3 centre = vec3Of(across["center"]);
    CHECK(std::abs(centre.x - 120.0f) < chin->halfGap);
    CHECK(std::abs(centre.y - test::chinFront(*chin->whole, centre.x, centre.z).y) < 1.0f);
    CHECK(across["fit"]["holes_per_side"] == nlohmann::json::array({2, 2}));
}
