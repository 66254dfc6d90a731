// `platefit place` with a fracture line: --across centres the plate on the line
// and aims it perpendicular to it, --fracture only counts the holes against
// it, --parallel adds the second plate, --save-plan stores the line; every bad
// input is a message naming it and a non-zero exit. The expectations come from
// the synthetic surfaces' geometry: planes, and a plane with a 3 mm slot.
#include <doctest/doctest.h>

#include <cmath>
#include <fstream>

#include <nlohmann/json.hpp>

#include "cli/cli.h"
#include "cli_runner.h"
#include "planning/plan/plan.h"
#include "support/synthetic_surfaces.h"

using namespace platefit;
using test::contains;
using test::runPlatefit;
using test::vec3Of;

namespace {

constexpr float kSlotHalfWidth = 1.5f;
constexpr float kRightAngleCosine = 0.0175f; // cos(89 degrees)

nlohmann::json readJson(const std::filesystem::path& path)
{
    std::ifstream in(path);
    return nlohmann::json::parse(in);
}

nlohmann::json placed(const std::vector<std::string>& words)
{
    const auto run = runPlatefit(words);
    REQUIRE_MESSAGE(run.code == ExitOk, run.err);
    return nlohmann::json::parse(run.out);
}

bool hasReason(const nlohmann::json& report, const std::string& reason)
{
    for (const auto& given : report["fit"]["reasons"]) {
        if (given == reason) {
            return true;
        }
    }
    return false;
}

} // namespace

TEST_CASE("--across on a slot: centred on the line and the gap, perpendicular, two screws a side, saved")
{
    const auto folder = test::cliFolder("place_across_slot");
    const std::string mesh =
        test::writeMeshFile(test::slotPlaneMesh(100.0f, kSlotHalfWidth, 0.5f), folder / "slot.stl");
    // The line along the slot's left rim (x = -1.5), given 1 mm above the bone.
    const auto run = runPlatefit(
        {"place", "--mesh", mesh, "--plate", "M-4320", "--across", "-1.5,-20,1:-1.5,0,1:-1.5,20,1",
         "--center", "4,3,0", "--json", (folder / "report.json").string(), "--out",
         (folder / "plates.stl").string(), "--save-plan", (folder / "plan.json").string()});
    REQUIRE_MESSAGE(run.code == ExitOk, run.err);
    CHECK(contains(run.err, "2 holes on bone left of fracture 1, 2 right"));
    const nlohmann::json report = readJson(folder / "report.json");
    // On the line where it passes nearest the centre given, across it.
    CHECK(glm::distance(vec3Of(report["center"]), glm::vec3(-1.5f, 3.0f, 0.0f)) < 0.01f);
    CHECK(std::abs(vec3Of(report["direction"]).y) < kRightAngleCosine);
    // M-4320's long bar over the slot: its holes 6 mm either side of the slot's middle.
    const float expected[] = {-12.0f, -6.0f, 6.0f, 12.0f};
    REQUIRE(report["rings"].size() == 4);
    std::vector<float> ringX;
    for (const auto& ring : report["rings"]) {
        ringX.push_back(vec3Of(ring["center"]).x);
        CHECK(std::abs(vec3Of(ring["center"]).y - 3.0f) < 0.05f);
    }
    std::sort(ringX.begin(), ringX.end());
    for (std::size_t i = 0; i < 4; ++i) {
        CHECK(std::abs(ringX[i] - expected[i]) < 0.1f);
    }
    CHECK(report["fit"]["holes_per_side"] == nlohmann::json::array({2, 2}));
    CHECK(report["fit"]["verdict"] == "fits");
    CHECK(report["fracture"]["length_mm"].get<float>() == doctest::Approx(40.0f).epsilon(1e-3));
    CHECK(vec3Of(report["fracture"]["points"][0]) == glm::vec3(-1.5f, -20.0f, 0.0f));

    const auto plan = loadPlan(folder / "plan.json");
    REQUIRE_MESSAGE(plan.ok(), (plan.ok() ? "" : plan.error()));
    REQUIRE(plan->fractures.size() == 1);
    CHECK(plan->fractures[0].points.size() == 3);
    CHECK(plan->fractures[0].points[2] == glm::vec3(-1.5f, 20.0f, 0.0f)); // snapped to the bone
    REQUIRE(plan->plates.size() == 1);
    CHECK(plan->plates[0].across == std::optional<int>(0));
    CHECK(plan->plates[0].kept);
    CHECK(loadMesh(folder / "plates.stl").ok());

    // The saved plan exported and reported: the plate is counted against its
    // line there too (the plan's lines are traced again on the bone).
    const auto exported = runPlatefit(
        {"export", "--plan", (folder / "plan.json").string(), "--json", (folder / "export.json").string()});
    REQUIRE_MESSAGE(exported.code == ExitOk, exported.err);
    CHECK_FALSE(contains(exported.err, "not among the plan's lines"));
    const nlohmann::json plates = readJson(folder / "export.json")["plates"];
    REQUIRE(plates.size() == 1);
    CHECK(plates[0]["fit"]["holes_per_side"] == nlohmann::json::array({2, 2}));
    CHECK(plates[0]["fit"]["verdict"] == "fits");
}

TEST_CASE("--across without --center: the line's middle; a diagonal line gives a diagonal plate")
{
    const auto folder = test::cliFolder("place_across_middle");
    const std::string mesh = test::writeMeshFile(test::planeMesh(100.0f, 1.0f), folder / "plane.stl");
    const nlohmann::json report = placed(
        {"place", "--mesh", mesh, "--plate", "M-4138", "--across", "-10,-10,0:20,20,0", "--json", "-"});
    CHECK(glm::distance(vec3Of(report["center"]), glm::vec3(5.0f, 5.0f, 0.0f)) < 0.01f);
    const glm::vec3 direction = vec3Of(report["direction"]);
    CHECK(std::abs(glm::dot(direction, glm::normalize(glm::vec3(1, 1, 0)))) < kRightAngleCosine);
    CHECK(report["fit"]["holes_per_side"] == nlohmann::json::array({2, 2}));
    CHECK(report["warning"] == "no gap under the plate");
    CHECK_FALSE(report.contains("parallel"));
}

TEST_CASE("--parallel: the second plate the given distance along the line, either way, both in the outputs")
{
    const auto folder = test::cliFolder("place_parallel");
    const std::string mesh = test::writeMeshFile(test::planeMesh(100.0f, 1.0f), folder / "plane.stl");
    for (const float offset : {10.0f, -10.0f, 25.0f}) {
        CAPTURE(offset);
        const auto plan = folder / "plan.json";
        const auto out = folder / "plates.stl";
        const nlohmann::json report =
            placed({"place", "--mesh", mesh, "--plate", "M-4322", "--across", "0,-30,0:0,30,0", "--center",
                    "5,3,0", "--parallel", std::to_string(offset), "--json", "-", "--out", out.string(),
                    "--save-plan", plan.string()});
        REQUIRE(report.contains("parallel"));
        const nlohmann::json& second = report["parallel"];
        CHECK(second["article"] == "M-4322");
        CHECK(glm::distance(vec3Of(second["center"]), glm::vec3(0.0f, 3.0f + offset, 0.0f)) < 0.01f);
        CHECK(std::abs(vec3Of(second["direction"]).y) < kRightAngleCosine);
        CHECK(second["fit"]["holes_per_side"] == nlohmann::json::array({3, 3}));
        const auto both = loadMesh(out);
        REQUIRE(both.ok());
        CHECK(both->mesh.triangles.size() ==
              report["triangles"].get<std::size_t>() + second["triangles"].get<std::size_t>());
        const auto saved = loadPlan(plan);
        REQUIRE(saved.ok());
        REQUIRE(saved->plates.size() == 2);
        CHECK(saved->plates[1].across == std::optional<int>(0));
        CHECK(saved->plates[1].kept);
        CHECK(glm::distance(saved->plates[1].centre, glm::vec3(0.0f, 3.0f + offset, 0.0f)) < 0.01f);
    }
    // The line is 60 mm long: 30 mm past the plate at y = 3 is past its end.
    const auto past = runPlatefit({"place", "--mesh", mesh, "--plate", "M-4322", "--across", "0,-30,0:0,30,0",
                                   "--center", "5,3,0", "--parallel", "30"});
    CHECK(past.code == ExitPlacementFailed);
    CHECK(contains(past.err,
                   "fracture 1 is 60.0 mm long: 30.0 mm along it from the plate is past its last point"));
}

TEST_CASE("--fracture only records the line: the plate is placed as given, its holes counted against it")
{
    const auto folder = test::cliFolder("place_fracture");
    const std::string mesh = test::writeMeshFile(test::planeMesh(100.0f, 1.0f), folder / "plane.stl");
    // Along +Y with the normal +Z: left is -X. M-4138 along X at x = 0.75 has
    // holes at -8.25, -2.25, 3.75 and 9.75: hole 2's rim 2.25 - 1.05 mm from the line.
    const nlohmann::json near = placed({"place", "--mesh", mesh, "--plate", "M-4138", "--center", "0.75,0,0",
                                        "--fracture", "0,-20,0:0,20,0", "--json", "-"});
    CHECK(glm::distance(vec3Of(near["center"]), glm::vec3(0.75f, 0.0f, 0.0f)) < 1e-3f);
    CHECK(glm::distance(vec3Of(near["direction"]), glm::vec3(1, 0, 0)) < 1e-3f);
    CHECK(near["fit"]["holes_per_side"] == nlohmann::json::array({2, 2}));
    CHECK(near["fit"]["verdict"] == "check");
    CHECK(near["fit"]["reasons"] == nlohmann::json::array({"hole 2 is 1.2 mm from fracture 1"}));

    // At x = 6 (holes at -3, 3, 9, 15), turned a quarter: one screw left of the line.
    const nlohmann::json shifted = placed({"place", "--mesh", mesh, "--plate", "M-4138", "--center", "6,0,0",
                                           "--fracture", "0,-20,0:0,20,0", "--json", "-"});
    CHECK(shifted["fit"]["holes_per_side"] == nlohmann::json::array({1, 3}));
    CHECK(hasReason(shifted, "1 screw left of fracture 1, needs 2"));

    // Without a line the report has no sides.
    const nlohmann::json alone =
        placed({"place", "--mesh", mesh, "--plate", "M-4138", "--center", "6,0,0", "--json", "-"});
    CHECK_FALSE(alone["fit"].contains("holes_per_side"));
    CHECK_FALSE(alone.contains("fracture"));
}

TEST_CASE("bad fracture options are usage errors naming the option and the problem")
{
    const auto folder = test::cliFolder("place_fracture_usage");
    const std::string mesh = test::writeMeshFile(test::planeMesh(60.0f, 2.0f), folder / "plane.stl");
    const std::vector<std::string> plate{"place", "--mesh", mesh, "--plate", "M-4138"};
    const auto with = [&](std::vector<std::string> extra) {
        std::vector<std::string> words = plate;
        words.insert(words.end(), extra.begin(), extra.end());
        return words;
    };
    std::string manyPoints = "0,0,0";
    for (int i = 1; i <= 1000; ++i) {
        manyPoints += ":" + std::to_string(i % 20) + ",0,0";
    }
    const struct {
        std::vector<std::string> words;
        std::string message;
    } cases[] = {
        {with({"--across", "0,0,0"}), "--across: a fracture line needs two or more points"},
        {with({"--across", "0,0,0:1,2"}), "--across point 2 '1,2' is not X,Y,Z"},
        {with({"--across", "0,0,0:"}), "--across point 2 '' is not X,Y,Z"},
        {with({"--across", "a,b,c:1,2,3"}), "--across point 1 'a,b,c' is not X,Y,Z"},
        {with({"--across", "0,0,0;1,0,0"}), "point 1 '0,0,0;1,0,0' is not X,Y,Z"},
        {with({"--across", "0,0,0:nan,0,0"}), "point 2 'nan,0,0' is not X,Y,Z"},
        {with({"--across", "0,0,0:1e5,0,0"}),
         "--across point 2 X must be between -10000 and 10000 mm, not 100000"},
        {with({"--fracture", "0,0,0:0,-20000,0", "--center", "0,0,0"}),
         "--fracture point 2 Y must be between -10000 and 10000 mm, not -20000"},
        {with({"--across", manyPoints}), "--across: a line of at most 1000 points, got 1001"},
        {with({"--across", "0,0,0:1,0,0", "--fracture", "0,0,0:1,0,0"}), "--across and --fracture both"},
        {with({"--across", "0,0,0:1,0,0", "--angle", "30"}), "--angle cannot be used with --across"},
        {with({"--fracture", "0,-9,0:0,9,0"}), "missing --center"},
        {with({"--center", "0,0,0", "--parallel", "10"}), "give the line with --across or --fracture"},
        {with({"--across", "0,-9,0:0,9,0", "--parallel", "ten"}), "--parallel: expected a number, got 'ten'"},
        {with({"--across", "0,-9,0:0,9,0", "--parallel", "inf"}), "--parallel: expected a number, got 'inf'"},
        {with({"--across", "0,-9,0:0,9,0", "--parallel", "2"}),
         "--parallel: the second plate's distance along the line must be 5 to 100 mm either way"},
        {with({"--across", "0,-9,0:0,9,0", "--parallel", "-4.9"}),
         "either way (negative: toward the line's first point), not -4.9"},
        {with({"--across", "0,-9,0:0,9,0", "--parallel", "0"}), "must be 5 to 100 mm"},
        {with({"--across", "0,-9,0:0,9,0", "--parallel", "100.5"}),
         "--parallel must be between -100 and 100 mm, not 100.5"},
        {with({"--across"}), "--across needs a value"},
        {with({"--across", "0,-9,0:0,9,0", "--parallel"}), "--parallel needs a value"},
    };
    for (const auto& bad : cases) {
        const auto run = runPlatefit(bad.words);
        CHECK_MESSAGE(run.code == ExitUsage, bad.message);
        CHECK_MESSAGE(contains(run.err, bad.message), run.err);
    }
}

TEST_CASE("a fracture line the bone cannot hold fails with exit 4 and says why")
{
    const auto folder = test::cliFolder("place_fracture_far");
    const std::string mesh = test::writeMeshFile(test::planeMesh(60.0f, 2.0f), folder / "plane.stl");
    const struct {
        std::vector<std::string> line;
        std::string message;
    } cases[] = {
        {{"--across", "0,0,0:0,10,40"}, "fracture 1: no surface within"},
        {{"--across", "0,0,0:0,10,40"}, "of fracture point 2 (0.0, 10.0, 40.0)"},
        {{"--fracture", "0,0,30:0,10,0", "--center", "0,0,0"}, "of fracture point 1 (0.0, 0.0, 30.0)"},
        // Both points above the same spot of the bone.
        {{"--across", "3,4,1:3,4,2"}, "its points snap to one point on the bone"},
    };
    for (const auto& bad : cases) {
        std::vector<std::string> words{"place", "--mesh", mesh, "--plate", "M-4138"};
        words.insert(words.end(), bad.line.begin(), bad.line.end());
        const auto run = runPlatefit(words);
        CHECK_MESSAGE(run.code == ExitPlacementFailed, bad.message);
        CHECK_MESSAGE(contains(run.err, bad.message), run.err);
    }
}
