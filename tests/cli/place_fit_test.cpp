// The fit in the command line: `place --json` carries it under the issue's
// names, `place --center-on-gap` slides the plate onto a gap (or warns that
// there is none) and its plan keeps the plate where it was slid, and
// `export --json` reports every plate of a plan in plan order.
#include <doctest/doctest.h>

#include <fstream>
#include <optional>

#include <nlohmann/json.hpp>

#include "cli/cli.h"
#include "cli_runner.h"
#include "mesh/mesh_io.h"
#include "planning/bone/detail/bone_hash.h"
#include "planning/plan/plan.h"
#include "support/synthetic_surfaces.h"

using namespace platefit;
using test::contains;
using test::runPlatefit;

namespace {

nlohmann::json readJson(const std::filesystem::path& path)
{
    std::ifstream in(path);
    return nlohmann::json::parse(in);
}

float ringX(const nlohmann::json& report, std::size_t i)
{
    return report["rings"][i]["center"][0].get<float>();
}

} // namespace

TEST_CASE("place --json reports the fit under the issue's names: on a sphere the plate fits")
{
    const auto folder = test::cliFolder("place_fit_sphere");
    const TriMesh sphere = test::sphereMesh(50.0f, 6);
    const std::string mesh = test::writeMeshFile(sphere, folder / "sphere.stl");
    const auto run =
        runPlatefit({"place", "--mesh", mesh, "--plate", "M-4322", "--center", "0,0,52", "--json", "-"});
    REQUIRE_MESSAGE(run.code == ExitOk, run.err);
    CHECK(contains(run.err, "fits"));
    const auto report = nlohmann::json::parse(run.out);
    CHECK(report["surface_triangles"] == sphere.triangles.size());
    const auto& fit = report["fit"];
    for (const char* field : {"max_gap_mm", "mean_gap_mm", "max_penetration_mm", "area_within_0_5mm",
                              "area_within_1_5mm", "verdict", "reasons"}) {
        CHECK_MESSAGE(fit.contains(field), field);
    }
    // A flat ring on a sphere of radius 50 stands off it at its rim by the
    // sagitta r^2 / 2R of its outer radius 2.5 mm.
    CHECK(fit["max_gap_mm"].get<float>() == doctest::Approx(2.5f * 2.5f / 100.0f).epsilon(0.3));
    CHECK(fit["area_within_0_5mm"].get<float>() == doctest::Approx(1.0f));
    CHECK(fit["verdict"] == "fits");
    CHECK(fit["reasons"].empty());
    REQUIRE(report["rings"].size() == 6);
    for (const auto& ring : report["rings"]) {
        CHECK(ring["on_bone"] == true);
        CHECK(ring["gap_mm"].get<float>() < 0.01f);
        // A solid sphere: bone to the 20 mm cap under every hole, so the longest screw.
        CHECK(ring["bone_thickness_mm"].get<float>() == doctest::Approx(20.0f));
        CHECK(ring["screw_mm"] == 8.0);
    }
    REQUIRE(report["bridges"].size() == 5);
    for (const auto& bridge : report["bridges"]) {
        // Neighbouring rings 6 mm apart on a sphere of radius 50: 6/50 rad between their normals.
        CHECK(bridge["bend_deg"].get<float>() == doctest::Approx(6.0f / 50.0f * 57.29578f).epsilon(0.05));
    }
    CHECK(report["spans"].empty());
    CHECK(report["shift_mm"] == 0.0);
    for (const char* step : {"load", "bvh", "snap", "baseline", "implant", "fit", "write", "total"}) {
        CHECK_MESSAGE(report["timings_ms"].contains(step), step);
    }
    CHECK(report["timings_ms"]["fit"].get<double>() > 0.0);
}

TEST_CASE("place --center-on-gap slides the plate onto a slot, its plan keeps it there, export reopens it")
{
    const auto folder = test::cliFolder("place_centre_on_gap");
    const std::string mesh =
        test::writeMeshFile(test::slotPlaneMesh(100.0f, 1.5f, 0.5f), folder / "slot.stl");
    const auto plan = folder / "plan.json";
    // M-4320 clicked 5 mm beside the slot |x| < 1.5: its long middle bar moves over it.
    const auto run =
        runPlatefit({"place", "--mesh", mesh, "--plate", "M-4320", "--center", "5,0,0", "--center-on-gap",
                     "--json", (folder / "placed.json").string(), "--save-plan", plan.string()});
    REQUIRE_MESSAGE(run.code == ExitOk, run.err);
    CHECK_FALSE(contains(run.err, "warning"));
    const auto placed = readJson(folder / "placed.json");
    CHECK(placed["shift_mm"].get<float>() == doctest::Approx(-5.0f).epsilon(0.01));
    REQUIRE(placed["spans"].size() == 1);
    REQUIRE(placed["rings"].size() == 4);
    CHECK(ringX(placed, 1) == doctest::Approx(-6.0f).epsilon(0.02)); // the middle holes either side of x = 0
    CHECK(ringX(placed, 2) == doctest::Approx(6.0f).epsilon(0.02));
    CHECK(placed["fit"]["verdict"] == "fits");
    // The centre stays where it was clicked, on bone; the shift is planned.
    CHECK(placed["center"][0].get<float>() == doctest::Approx(5.0f));
    const std::string planText = [&] {
        std::ifstream in(plan);
        return std::string(std::istreambuf_iterator<char>(in), {});
    }();
    CHECK(contains(planText, "\"shift_mm\""));
    CHECK(contains(planText, "\"version\": 3")); // the current format (plates by id, offsets)
    const auto loaded = loadPlan(plan);
    REQUIRE(loaded.ok());
    REQUIRE(loaded->plates.size() == 1);
    CHECK(loaded->plates[0].shift == placed["shift_mm"].get<float>());

    const auto exported =
        runPlatefit({"export", "--plan", plan.string(), "--json", (folder / "report.json").string()});
    REQUIRE_MESSAGE(exported.code == ExitOk, exported.err);
    const auto report = readJson(folder / "report.json");
    REQUIRE(report["plates"].size() == 1);
    const auto& reopened = report["plates"][0];
    CHECK(reopened["shift_mm"] == placed["shift_mm"]);
    for (std::size_t i = 0; i < 4; ++i) {
        CHECK(ringX(reopened, i) == doctest::Approx(ringX(placed, i)).epsilon(1e-4));
    }
}

TEST_CASE("place --center-on-gap with no gap under the plate warns and places it as given")
{
    const auto folder = test::cliFolder("place_no_gap");
    const std::string mesh = test::writeMeshFile(test::planeMesh(100.0f, 1.0f), folder / "plane.stl");
    const std::vector<std::string> place{"place",    "--mesh", mesh,     "--plate", "M-4138",
                                         "--center", "5,0,0",  "--json", "-"};
    const auto asGiven = runPlatefit(place);
    std::vector<std::string> centring = place;
    centring.push_back("--center-on-gap");
    const auto run = runPlatefit(centring);
    REQUIRE_MESSAGE(run.code == ExitOk, run.err);
    CHECK(contains(run.err, "platefit place: warning: no gap under the plate"));
    const auto report = nlohmann::json::parse(run.out);
    CHECK(report["warning"] == "no gap under the plate");
    CHECK(report["shift_mm"] == 0.0);
    const auto given = nlohmann::json::parse(asGiven.out);
    CHECK(report["rings"] == given["rings"]);
}

TEST_CASE("export --json reports every plate in plan order, one that cannot be built with its problem")
{
    const auto folder = test::cliFolder("export_json");
    test::writeMeshFile(test::sphereMesh(50.0f, 6), folder / "sphere.stl");
    Plan plan;
    plan.meshPath = folder / "sphere.stl";
    plan.meshHash = hashFile(plan.meshPath).value();
    plan.plates.push_back({"M-4322", {0, 0, 50}, {1, 0, 0}, {}, BaselineMethod::Walk, 1.0f, true});
    plan.plates.push_back({"M-0000", {0, 0, -50}, {1, 0, 0}, {}, BaselineMethod::Walk, 1.0f, true});
    plan.plates.push_back({"M-4138", {50, 0, 0}, {0, 0, 1}, {}, BaselineMethod::Walk, 1.0f, false});
    REQUIRE(savePlan(plan, folder / "plan.json").ok());
    const auto run = runPlatefit({"export", "--plan", (folder / "plan.json").string(), "--out",
                                  (folder / "plates.stl").string(), "--json", "-"});
    CHECK(run.code == ExitPlacementFailed);
    CHECK(contains(run.err, "plate 2 (M-0000)"));
    CHECK(contains(run.out, "wrote "));
    const auto report = nlohmann::json::parse(run.out.substr(run.out.find('{')));
    REQUIRE(report["plates"].size() == 3);
    CHECK(report["plates"][0]["article"] == "M-4322");
    CHECK(report["plates"][0]["rings"].size() == 6);
    CHECK(report["plates"][0]["fit"]["verdict"] == "fits");
    CHECK(report["plates"][1]["article"] == "M-0000");
    CHECK(report["plates"][1]["fit"].is_null());
    CHECK(contains(report["plates"][1]["problem"].get<std::string>(), "unknown plate"));
    CHECK(report["plates"][2]["article"] == "M-4138");
    CHECK(report["plates"][2]["rings"].size() == 4);

    CHECK(runPlatefit({"export", "--plan", (folder / "plan.json").string()}).code == ExitUsage);
    const auto separateAlone =
        runPlatefit({"export", "--plan", (folder / "plan.json").string(), "--json", "-", "--separate"});
    CHECK(separateAlone.code == ExitUsage);
    CHECK(contains(separateAlone.err, "--separate needs --out"));
}

TEST_CASE("place --json on a slab of thickness t: every hole sees t and gets the longest screw 0.5 mm inside")
{
    const auto folder = test::cliFolder("place_fit_slab");
    struct Case {
        float thickness;
        std::optional<double> screw; // the longest of 4..8 mm that is at most t - 0.5 mm
        const char* verdict;
    };
    for (const Case& c :
         {Case{6.0f, 5.0, "fits"}, Case{8.7f, 8.0, "fits"}, Case{4.2f, std::nullopt, "check"}}) {
        CAPTURE(c.thickness);
        const std::string mesh =
            test::writeMeshFile(test::gridBoxMesh({-40.0f, -20.0f, -c.thickness}, {40.0f, 20.0f, 0.0f}, 0.5f),
                                folder / "slab.stl");
        const auto run =
            runPlatefit({"place", "--mesh", mesh, "--plate", "M-4322", "--center", "0,0,0", "--json", "-"});
        REQUIRE_MESSAGE(run.code == ExitOk, run.err);
        const auto report = nlohmann::json::parse(run.out);
        REQUIRE(report["rings"].size() == 6);
        for (const auto& ring : report["rings"]) {
            CHECK(ring["on_bone"] == true);
            CHECK(ring["gap_mm"].get<float>() < 0.01f);
            CHECK(ring["bone_thickness_mm"].get<float>() == doctest::Approx(c.thickness).epsilon(0.05 / 4));
            if (c.screw) {
                CHECK(ring["screw_mm"] == *c.screw);
            } else {
                CHECK(ring["screw_mm"].is_null());
            }
            // The screw axis points into the slab, the centre is the bottom of the hole (on the top face).
            CHECK(ring["screw_axis"][2].get<float>() == doctest::Approx(-1.0f));
            CHECK(std::abs(ring["center"][2].get<float>()) < 0.01f);
        }
        CHECK(report["fit"]["verdict"] == c.verdict);
        CHECK(report["fit"]["max_gap_mm"].get<float>() < 0.01f);
        CHECK(report["fit"]["reasons"].size() == (c.screw ? 0u : 6u)); // one per hole with no screw
    }
}

TEST_CASE("bad input to the fit's options: a clear message naming the problem, and a non-zero exit")
{
    const auto folder = test::cliFolder("place_fit_bad");
    const std::string mesh = test::writeMeshFile(test::planeMesh(100.0f, 1.0f), folder / "plane.stl");
    const auto flagWithValue = runPlatefit(
        {"place", "--mesh", mesh, "--plate", "M-4138", "--center", "0,0,0", "--center-on-gap=yes"});
    CHECK(flagWithValue.code == ExitUsage);
    CHECK(contains(flagWithValue.err, "--center-on-gap takes no value"));

    const std::string blocked = (folder / "no_folder" / "report.json").string();
    const auto unwritable =
        runPlatefit({"place", "--mesh", mesh, "--plate", "M-4138", "--center", "0,0,0", "--json", blocked});
    CHECK(unwritable.code == ExitBadInput);
    CHECK(contains(unwritable.err, blocked));

    Plan plan;
    plan.meshPath = folder / "plane.stl";
    plan.plates.push_back({"M-4138", {0, 0, 0}, {1, 0, 0}, {}, BaselineMethod::Walk, 1.0f, true});
    REQUIRE(savePlan(plan, folder / "plan.json").ok());
    const auto exportBlocked =
        runPlatefit({"export", "--plan", (folder / "plan.json").string(), "--json", blocked});
    CHECK(exportBlocked.code == ExitBadInput);
    CHECK(contains(exportBlocked.err, blocked));
    CHECK_FALSE(std::filesystem::exists(blocked));
    // A report written over the plan's own bone would lose it: refused, the bone unchanged.
    const auto boneSize = std::filesystem::file_size(folder / "plane.stl");
    const auto overBone = runPlatefit({"export", "--plan", (folder / "plan.json").string(), "--json", mesh});
    CHECK(overBone.code == ExitBadInput);
    CHECK(contains(overBone.err, "cannot write '" + mesh + "': it is the bone surface"));
    CHECK(std::filesystem::file_size(folder / "plane.stl") == boneSize);
    CHECK(loadMesh(folder / "plane.stl").ok());

    // A plan whose plate was slid farther than a plan may slide it names the file and the field.
    std::ofstream(folder / "far.json")
        << R"({"version": 1, "mesh": {"path": "plane.stl"}, "plates": [{"article": "M-4138", "center": [0, 0, 0],)"
        << R"( "direction": [1, 0, 0], "shift_mm": 1e9}]})";
    const auto far = runPlatefit({"export", "--plan", (folder / "far.json").string(), "--json", "-"});
    CHECK(far.code == ExitBadInput);
    CHECK(contains(far.err, "far.json"));
    CHECK(contains(far.err, "plates[0].shift_mm must be between"));
    CHECK(far.out.empty());
}
