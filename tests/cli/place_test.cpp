// `platefit place` on synthetic surfaces written to STL: the report agrees with
// the geometry (rings on the sphere, one per hole, a closed shell), the outputs
// are readable, and every bad input gives its exit code and a message naming it.
#include <doctest/doctest.h>

#include <fstream>
#include <iterator>

#include <nlohmann/json.hpp>

#include "cli/cli.h"
#include "cli_runner.h"
#include "mesh/mesh_topology.h"
#include "planning/bone/detail/bone_hash.h"
#include "planning/plan/plan.h"
#include "support/synthetic_surfaces.h"

using namespace platefit;
using test::contains;
using test::runPlatefit;
using test::vec3Of;

namespace {

constexpr float kRadius = 50.0f;

nlohmann::json readJson(const std::filesystem::path& path)
{
    std::ifstream in(path);
    return nlohmann::json::parse(in);
}

} // namespace

TEST_CASE("placing M-4322 on a sphere: report, STL and plan agree with the sphere")
{
    const auto folder = test::cliFolder("place_sphere");
    const std::string mesh = test::writeMeshFile(test::sphereMesh(kRadius, 6), folder / "sphere.stl");
    const auto run =
        runPlatefit({"place", "--mesh", mesh, "--plate", "M-4322", "--center", "3,-2,56", "--angle", "30",
                     "--out", (folder / "plate.stl").string(), "--json", (folder / "report.json").string(),
                     "--save-plan", (folder / "plan.json").string()});
    REQUIRE_MESSAGE(run.code == ExitOk, run.err);

    const nlohmann::json report = readJson(folder / "report.json");
    CHECK(report["article"] == "M-4322");
    const glm::vec3 centre = vec3Of(report["center"]);
    const glm::vec3 normal = vec3Of(report["normal"]);
    const glm::vec3 direction = vec3Of(report["direction"]);
    CHECK(glm::length(centre) == doctest::Approx(kRadius).epsilon(1e-4));
    // Snapped to the nearest point: on the ray from the sphere's centre through the given point.
    CHECK(glm::dot(glm::normalize(centre), glm::normalize(glm::vec3(3, -2, 56))) > 0.99999f);
    CHECK(glm::dot(normal, glm::normalize(centre)) > 0.9998f);
    CHECK(std::abs(glm::dot(direction, normal)) < 1e-3f);
    CHECK(report["angle_deg"].get<float>() == doctest::Approx(30.0f).epsilon(1e-3));

    const auto& baseline = report["baseline"];
    REQUIRE(baseline.size() >= 37);
    for (const auto& sample : baseline) {
        CHECK(glm::length(vec3Of(sample["p"])) == doctest::Approx(kRadius).epsilon(2e-4));
        CHECK(sample.contains("n"));
        CHECK(sample.contains("s"));
    }
    REQUIRE(report["rings"].size() == 6);
    for (const auto& ring : report["rings"]) {
        CHECK(glm::length(vec3Of(ring["center"])) == doctest::Approx(kRadius).epsilon(2e-4));
        CHECK(glm::dot(vec3Of(ring["normal"]), glm::normalize(vec3Of(ring["center"]))) > 0.9998f);
    }
    CHECK(report["closed"] == true);
    CHECK(report["volume_mm3"].get<double>() > 0.0);
    for (const char* step : {"load", "bvh", "baseline", "implant"}) {
        CHECK(report["timings_ms"].contains(step));
    }

    const auto plate = loadMesh(folder / "plate.stl");
    REQUIRE(plate.ok());
    CHECK(plate->mesh.triangles.size() == report["triangles"].get<std::size_t>());
    const ShellCheck shell = checkShell(plate->mesh);
    CHECK(shell.closedOutward());
    CHECK(shell.volume == doctest::Approx(report["volume_mm3"].get<double>()).epsilon(1e-3));

    const auto plan = loadPlan(folder / "plan.json");
    REQUIRE(plan.ok());
    CHECK(plan->meshPath == std::filesystem::absolute(mesh));
    CHECK(plan->meshHash == hashFile(mesh).value());
    REQUIRE(plan->plates.size() == 1);
    CHECK(plan->plates[0].id == "M-4322");
    CHECK(plan->plates[0].kept);
    CHECK(glm::length(plan->plates[0].centre - centre) < 1e-4f);
    CHECK(glm::length(plan->plates[0].direction - direction) < 1e-4f);
}

TEST_CASE("the cascade method and a report on standard output")
{
    const auto folder = test::cliFolder("place_cascade");
    const std::string mesh = test::writeMeshFile(test::sphereMesh(kRadius, 6), folder / "sphere.stl");
    const auto run = runPlatefit({"place", "--mesh", mesh, "--plate", "M-4138", "--center", "0,50,0",
                                  "--method", "cascade", "--accuracy", "0.5", "--json", "-"});
    REQUIRE_MESSAGE(run.code == ExitOk, run.err);
    const auto report = nlohmann::json::parse(run.out);
    CHECK(report["method"] == "cascade");
    CHECK(report["rings"].size() == 4);
    CHECK(report["closed"] == true);
    // Samples every 0.5 mm over 23 / 2 + 1 mm each side.
    CHECK(report["baseline"].size() >= 50);
}

TEST_CASE("place --offset: the plate's compression offset in its report and its plan, its names beside it")
{
    const auto folder = test::cliFolder("place_offset");
    const std::string mesh = test::writeMeshFile(test::sphereMesh(kRadius, 5), folder / "sphere.stl");
    const auto run =
        runPlatefit({"place", "--mesh", mesh, "--plate", "M-4138", "--center", "0,0,50", "--offset", "1.5",
                     "--json", "-", "--save-plan", (folder / "plan.json").string()});
    REQUIRE_MESSAGE(run.code == ExitOk, run.err);
    const auto report = nlohmann::json::parse(run.out);
    CHECK(report["offset_mm"] == 1.5);
    CHECK(report["plate"] == "M-4138");
    CHECK(report["article"] == "M-4138"); // a straight plate's article is its id
    const auto plan = loadPlan(folder / "plan.json");
    REQUIRE(plan.ok());
    REQUIRE(plan->plates.size() == 1);
    CHECK(plan->plates[0].offsetMm == 1.5f);
    CHECK(plan->plates[0].id == "M-4138");

    // Without --offset the plate lies on the bone: 0, and the plan says nothing of it.
    const auto flat = runPlatefit({"place", "--mesh", mesh, "--plate", "M-4138", "--center", "0,0,50",
                                   "--json", "-", "--save-plan", (folder / "flat.json").string()});
    REQUIRE_MESSAGE(flat.code == ExitOk, flat.err);
    CHECK(nlohmann::json::parse(flat.out)["offset_mm"] == 0.0);
    CHECK(loadPlan(folder / "flat.json")->plates[0].offsetMm == 0.0f);
    std::ifstream saved(folder / "flat.json");
    CHECK_FALSE(contains(std::string(std::istreambuf_iterator<char>(saved), {}), "offset_mm"));
    CHECK(contains(runPlatefit({"place", "--help"}).out, "--offset MM"));
}

TEST_CASE("bad arguments are usage errors naming the option")
{
    const auto folder = test::cliFolder("place_usage");
    const std::string mesh = test::writeMeshFile(test::sphereMesh(kRadius, 3), folder / "sphere.stl");
    const std::vector<std::string> good{"place", "--mesh", mesh, "--plate", "M-4322", "--center", "0,0,50"};
    const auto without = [&](const std::string& option) {
        std::vector<std::string> words;
        for (std::size_t i = 0; i < good.size(); ++i) {
            if (good[i] == option) {
                ++i;
            } else {
                words.push_back(good[i]);
            }
        }
        return words;
    };
    const auto with = [&](std::vector<std::string> extra) {
        std::vector<std::string> words = good;
        words.insert(words.end(), extra.begin(), extra.end());
        return words;
    };
    struct Case {
        std::vector<std::string> words;
        std::string message;
    };
    const Case cases[] = {
        {without("--mesh"), "missing --mesh"},
        {without("--plate"), "missing --plate"},
        {without("--center"), "missing --center"},
        {{"place", "--mesh", mesh, "--plate", "M-9999", "--center", "0,0,50"}, "unknown plate 'M-9999'"},
        {{"place", "--mesh", mesh, "--plate", "M-4322", "--center", "0,50"}, "--center: expected X,Y,Z"},
        {{"place", "--mesh", mesh, "--plate", "M-4322", "--center", "0,a,50"}, "got '0,a,50'"},
        {{"place", "--mesh", mesh, "--plate", "M-4322", "--center", "0,0,50,1"}, "--center: expected X,Y,Z"},
        {with({"--angle", "north"}), "--angle: expected a number"},
        {with({"--method", "fly"}), "--method: expected walk or cascade"},
        {with({"--accuracy", "0"}), "--accuracy must be between 0.1 and 5 mm, not 0"},
        {with({"--scale", "-2"}), "--scale must be between 0.001 and 1000, not -2"},
        {with({"--colour", "red"}), "unknown option --colour"},
        {with({"--out"}), "--out needs a value"},
        {with({"stray"}), "unexpected argument 'stray'"},
        {with({"--plate", "M-4138"}), "--plate is given twice"},
        {with({"--offset", "2.5"}), "--offset must be between 0 and 2 mm, not 2.5"},
        {with({"--offset", "-1"}), "--offset must be between 0 and 2 mm, not -1"},
        {with({"--offset", "x"}), "--offset: expected a number, got 'x'"},
        {with({"--offset"}), "--offset needs a value"},
    };
    for (const Case& c : cases) {
        const auto run = runPlatefit(c.words);
        CHECK_MESSAGE(run.code == ExitUsage, c.message);
        CHECK_MESSAGE(contains(run.err, c.message), run.err);
    }
}

TEST_CASE("an unreadable surface is exit 3 naming the file")
{
    const auto folder = test::cliFolder("place_unreadable");
    const std::string missing = (folder / "missing.stl").string();
    const auto run = runPlatefit({"place", "--mesh", missing, "--plate", "M-4322", "--center", "0,0,0"});
    CHECK(run.code == ExitBadInput);
    CHECK(contains(run.err, missing));

    std::ofstream(folder / "garbage.stl") << "solid nonsense\nfacet normal 0 0 1\n outer loop\n vertex 1 2\n";
    const auto garbage = runPlatefit(
        {"place", "--mesh", (folder / "garbage.stl").string(), "--plate", "M-4322", "--center", "0,0,0"});
    CHECK(garbage.code == ExitBadInput);
    CHECK(contains(garbage.err, "garbage.stl"));

    const std::string mesh = test::writeMeshFile(test::sphereMesh(kRadius, 3), folder / "sphere.stl");
    const std::string blocked = (folder / "no_folder" / "plate.stl").string();
    const auto unwritable =
        runPlatefit({"place", "--mesh", mesh, "--plate", "M-4138", "--center", "0,0,50", "--out", blocked});
    CHECK(unwritable.code == ExitBadInput);
    CHECK(contains(unwritable.err, blocked));
}

TEST_CASE("a centre far from the surface is not snapped: exit 4")
{
    const auto folder = test::cliFolder("place_far");
    const std::string mesh = test::writeMeshFile(test::sphereMesh(kRadius, 4), folder / "sphere.stl");
    // 30 mm above the sphere: more than a centre typed a little off the bone.
    const auto run = runPlatefit({"place", "--mesh", mesh, "--plate", "M-4322", "--center", "0,0,80"});
    CHECK(run.code == ExitPlacementFailed);
    CHECK(contains(run.err, "no surface within"));
}

TEST_CASE("a plate that runs into a hole fails with exit 4 and says where")
{
    const auto folder = test::cliFolder("place_hole");
    // 16 mm across: wider than the catalog's largest span (10 mm), so the path
    // cannot cross it; the rim is 3 mm from the centre.
    const std::string mesh =
        test::writeMeshFile(test::planeWithHoleMesh(100.0f, 8.0f, 1.0f), folder / "hole.stl");
    const auto report = folder / "report.json";
    const auto out = folder / "plate.stl";
    const auto run = runPlatefit({"place", "--mesh", mesh, "--plate", "M-4322", "--center", "11,0,0",
                                  "--json", report.string(), "--out", out.string()});
    CHECK(run.code == ExitPlacementFailed);
    CHECK(contains(run.err, "M-4322"));
    CHECK(contains(run.err, "surface ends"));
    CHECK_FALSE(std::filesystem::exists(out));
    // The report still says what happened, for the caller to show.
    const nlohmann::json json = readJson(report);
    CHECK(contains(json["problem"].get<std::string>(), "surface ends"));
    // and holds every field of a plate, empty: no rings, no shell.
    CHECK(json["rings"].empty());
    CHECK(json["triangles"] == 0);
    CHECK(json["closed"] == false);
    CHECK(json["volume_mm3"] == 0.0);

    // The same plate turned by 90 degrees clears the hole (it passes 3 mm beside it).
    CHECK(runPlatefit({"place", "--mesh", mesh, "--plate", "M-4322", "--center", "11,0,0", "--angle", "90"})
              .code == ExitOk);
}
