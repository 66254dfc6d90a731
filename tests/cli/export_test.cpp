// `platefit export`: the plates of a plan built on the plan's surface, in one
// file or one per plate, binary or ASCII; a plate that fails is named and the
// others are still written.
#include <doctest/doctest.h>

#include <fstream>

#include "cli/cli.h"
#include "cli_runner.h"
#include "mesh/mesh_topology.h"
#include "planning/bone/detail/bone_hash.h"
#include "planning/plan/plan.h"
#include "support/synthetic_surfaces.h"

using namespace platefit;
using test::contains;
using test::runPlatefit;

namespace {

// A plan beside its sphere: M-4322 on top, M-4138 on the side, and optionally a plate that cannot be built.
std::filesystem::path writeSpherePlan(const std::filesystem::path& folder, bool withBadPlate)
{
    test::writeMeshFile(test::sphereMesh(50.0f, 6), folder / "sphere.stl");
    Plan plan;
    plan.meshPath = folder / "sphere.stl";
    plan.meshHash = hashFile(plan.meshPath).value();
    plan.plates.push_back({"M-4322", {0, 0, 50}, {1, 0, 0}, {}, BaselineMethod::Walk, 1.0f, true});
    if (withBadPlate) {
        plan.plates.push_back({"M-0000", {0, 0, -50}, {1, 0, 0}, {}, BaselineMethod::Walk, 1.0f, true});
    }
    plan.plates.push_back({"M-4138", {50, 0, 0}, {0, 0, 1}, {}, BaselineMethod::Walk, 1.0f, false});
    const auto path = folder / "plan.json";
    REQUIRE(savePlan(plan, path).ok());
    return path;
}

} // namespace

TEST_CASE("two plates into one binary STL: two closed components")
{
    const auto folder = test::cliFolder("export_combined");
    const auto plan = writeSpherePlan(folder, false);
    const auto out = folder / "plates.stl";
    const auto run = runPlatefit({"export", "--plan", plan.string(), "--out", out.string()});
    REQUIRE_MESSAGE(run.code == ExitOk, run.err);
    CHECK(contains(run.out, "2 plates"));
    const ShellCheck shell = test::shellOfFile(out);
    CHECK(shell.closedOutward());
    CHECK(shell.components == 2);
}

TEST_CASE("--separate writes one file per plate, named by number and article; --ascii writes text")
{
    const auto folder = test::cliFolder("export_separate");
    const auto plan = writeSpherePlan(folder, false);
    const auto run = runPlatefit({"export", "--plan", plan.string(), "--out",
                                  (folder / "plates.stl").string(), "--separate", "--ascii"});
    REQUIRE_MESSAGE(run.code == ExitOk, run.err);
    CHECK_FALSE(std::filesystem::exists(folder / "plates.stl"));
    for (const char* name : {"plates_1_M-4322.stl", "plates_2_M-4138.stl"}) {
        const auto path = folder / name;
        REQUIRE_MESSAGE(std::filesystem::exists(path), name);
        std::string first;
        std::ifstream(path) >> first;
        CHECK(first == "solid");
        const ShellCheck shell = test::shellOfFile(path);
        CHECK(shell.closedOutward());
        CHECK(shell.components == 1);
    }
}

TEST_CASE("a plate that cannot be built is named, the others are written, exit 4")
{
    const auto folder = test::cliFolder("export_partial");
    const auto plan = writeSpherePlan(folder, true);
    const auto out = folder / "plates.stl";
    const auto run = runPlatefit({"export", "--plan", plan.string(), "--out", out.string()});
    CHECK(run.code == ExitPlacementFailed);
    CHECK(contains(run.err, "plate 2 (M-0000)"));
    CHECK(contains(run.err, "1 of 3 plates could not be built"));
    CHECK(test::shellOfFile(out).components == 2);

    const auto separate = runPlatefit(
        {"export", "--plan", plan.string(), "--out", (folder / "each.stl").string(), "--separate"});
    CHECK(separate.code == ExitPlacementFailed);
    CHECK(std::filesystem::exists(folder / "each_1_M-4322.stl"));
    CHECK_FALSE(std::filesystem::exists(folder / "each_2_M-0000.stl"));
    CHECK(std::filesystem::exists(folder / "each_3_M-4138.stl"));
}

TEST_CASE("a plan moved with its surface still exports; bad plans and a changed surface are reported")
{
    const auto folder = test::cliFolder("export_inputs");
    std::filesystem::create_directories(folder / "case");
    const auto plan = writeSpherePlan(folder / "case", false);
    std::filesystem::rename(folder / "case", folder / "moved");
    const auto moved = folder / "moved" / plan.filename();
    CHECK(runPlatefit({"export", "--plan", moved.string(), "--out", (folder / "a.stl").string()}).code ==
          ExitOk);

    // The surface file changes: still exported, with a warning.
    test::writeMeshFile(test::sphereMesh(50.0f, 5), folder / "moved" / "sphere.stl");
    const auto changed =
        runPlatefit({"export", "--plan", moved.string(), "--out", (folder / "b.stl").string()});
    CHECK(changed.code == ExitOk);
    CHECK(contains(changed.err, "has changed since the plan was saved"));

    std::filesystem::remove(folder / "moved" / "sphere.stl");
    const auto noMesh =
        runPlatefit({"export", "--plan", moved.string(), "--out", (folder / "c.stl").string()});
    CHECK(noMesh.code == ExitBadInput);
    CHECK(contains(noMesh.err, "sphere.stl"));

    std::ofstream(folder / "broken.json") << "{\"version\": ";
    const auto broken = runPlatefit(
        {"export", "--plan", (folder / "broken.json").string(), "--out", (folder / "d.stl").string()});
    CHECK(broken.code == ExitBadInput);
    CHECK(contains(broken.err, "broken.json"));

    const auto missing = runPlatefit({"export", "--out", (folder / "e.stl").string()});
    CHECK(missing.code == ExitUsage);
    CHECK(contains(missing.err, "missing --plan"));
}
