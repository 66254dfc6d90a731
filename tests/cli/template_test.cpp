// `platefit template`: a plan's kept plates into bending templates, one closed
// shell per group of touching regions, in one STL or one file each; bad input
// is named with a non-zero exit code; PrusaSlicer slices a template when it is
// installed.
#include <doctest/doctest.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "cli/cli.h"
#include "cli_runner.h"
#include "mesh/mesh_topology.h"
#include "planning/plan/plan.h"
#include "support/synthetic_surfaces.h"

using namespace platefit;
using test::contains;
using test::runPlatefit;

namespace {

// A plan beside its sphere: an M-4138 kept on top and one on the far side,
// and, when asked, one not kept.
std::filesystem::path writeSpherePlan(const std::filesystem::path& folder, bool kept = true)
{
    test::writeMeshFile(test::sphereMesh(50.0f, 5), folder / "sphere.stl");
    Plan plan;
    plan.meshPath = folder / "sphere.stl";
    plan.plates.push_back({"M-4138", {0, 0, 50}, {1, 0, 0}, {}, BaselineMethod::Walk, 1.0f, kept});
    plan.plates.push_back({"M-4138", {0, 0, -50}, {1, 0, 0}, {}, BaselineMethod::Walk, 1.0f, kept});
    const auto path = folder / "plan.json";
    REQUIRE(savePlan(plan, path).ok());
    return path;
}

} // namespace

TEST_CASE("template writes one closed shell per group of plates, together or one file each")
{
    const auto folder = test::cliFolder("template");
    const auto plan = writeSpherePlan(folder);
    const auto out = folder / "templates.stl";
    const auto run = runPlatefit({"template", "--plan", plan.string(), "--out", out.string()});
    REQUIRE_MESSAGE(run.code == ExitOk, run.err);
    CHECK(contains(run.out, "template 1 (plate 1: "));
    CHECK(contains(run.out, "template 2 (plate 2: "));
    const ShellCheck both = test::shellOfFile(out);
    CHECK(both.closedOutward());
    CHECK(both.components == 2);

    const auto holes = folder / "holes.stl";
    const auto withHoles =
        runPlatefit({"template", "--plan", plan.string(), "--out", holes.string(), "--holes"});
    REQUIRE_MESSAGE(withHoles.code == ExitOk, withHoles.err);
    // On the sphere every screw's axis reaches the base inside the outline.
    CHECK(contains(withHoles.out, "template 1 (plate 1: "));
    CHECK(contains(withHoles.out, "4 pilot holes (4 through, 0 blind)"));
    CHECK_FALSE(contains(withHoles.out, "blind, "));
    const ShellCheck drilled = test::shellOfFile(holes);
    CHECK(drilled.closedOutward());
    CHECK(drilled.components == 2);
    // Each hole's tube makes a handle: a genus-4 surface per template.
    CHECK(drilled.eulerCharacteristic == 2 * (2 - 2 * 4));
    CHECK(drilled.volume < both.volume);

    const auto separate = runPlatefit({"template", "--plan", plan.string(), "--out", out.string(),
                                       "--separate", "--margin", "4", "--base", "5"});
    REQUIRE_MESSAGE(separate.code == ExitOk, separate.err);
    for (const char* name : {"templates_1.stl", "templates_2.stl"}) {
        CAPTURE(name);
        const ShellCheck one = test::shellOfFile(folder / name);
        CHECK(one.closedOutward());
        CHECK(one.components == 1);
    }
}

TEST_CASE("template --holes on the skull: holes whose axes leave through the side are blind, each named")
{
    const std::filesystem::path skull = std::filesystem::path(PLATEFIT_SHARED_DATA_DIR) / "skull_yahoo.stl";
    if (!std::filesystem::exists(skull)) {
        MESSAGE("skipped: " << skull.string() << " is not there");
        return;
    }
    // Three M-4320 on the side of the face (template_skull_test's plates 1, 3
    // and 4): the first and third share a template, once refused for a hole
    // leaving through its side.
    const auto folder = test::cliFolder("template_skull_holes");
    Plan plan;
    plan.meshPath = skull;
    const float d = 0.70710678f;
    for (const auto& [centre, direction] :
         {std::pair{glm::vec3(-27.8353f, -27.8353f, -27.8353f), glm::vec3(d, -d, 0.0f)},
          std::pair{glm::vec3(-50.2409f, -50.2409f, 50.2409f), glm::vec3(d, -d, 0.0f)},
          std::pair{glm::vec3(-31.2715f, 0.0f, -31.2714f), glm::vec3(0.0f, -1.0f, 0.0f)}}) {
        plan.plates.push_back({"M-4320", centre, direction, {}, BaselineMethod::Walk, 1.0f, true});
    }
    const auto planPath = folder / "plan.json";
    REQUIRE(savePlan(plan, planPath).ok());
    const auto out = folder / "holes.stl";
    const auto run = runPlatefit({"template", "--plan", planPath.string(), "--out", out.string(), "--holes"});
    REQUIRE_MESSAGE(run.code == ExitOk, run.err);
    CAPTURE(run.out);
    // Each template's blind holes are counted in its line and named one a line after it.
    std::size_t through = 0, blindCounted = 0, blindNamed = 0, templates = 0;
    std::istringstream lines(run.out);
    for (std::string line; std::getline(lines, line);) {
        if (line.rfind("template ", 0) == 0) {
            ++templates;
            const auto at = line.find(" pilot holes (");
            REQUIRE(at != std::string::npos);
            std::size_t t = 0, b = 0;
            REQUIRE(std::sscanf(line.c_str() + at, " pilot holes (%zu through, %zu blind)", &t, &b) == 2);
            through += t;
            blindCounted += b;
        } else if (line.rfind("  plate ", 0) == 0) {
            CHECK(contains(line, ": blind, "));
            ++blindNamed;
        }
    }
    CHECK(templates == 2);
    CHECK(blindCounted >= 1);
    CHECK(blindNamed == blindCounted);
    CHECK(through + blindCounted == 12); // three plates of 4 holes
    CHECK(contains(run.out, "its axis leaves through the template's side"));
    // Only a hole through makes a handle: the two shells' Euler characteristic
    // is 2 - 2 (holes through) each.
    const ShellCheck shells = test::shellOfFile(out);
    CHECK(shells.closedOutward());
    CHECK(shells.components == 2);
    CHECK(shells.eulerCharacteristic == 2 * 2 - 2 * int(through));
}

TEST_CASE("template refuses bad input with a message naming it")
{
    const auto folder = test::cliFolder("template_bad");
    const auto plan = writeSpherePlan(folder);
    const std::string out = (folder / "t.stl").string();
    const auto missingPlan =
        runPlatefit({"template", "--plan", (folder / "none.json").string(), "--out", out});
    CHECK(missingPlan.code == ExitBadInput);
    CHECK(contains(missingPlan.err, "none.json"));

    for (const auto& [option, value] :
         {std::pair{"--margin", "0.5"}, std::pair{"--margin", "31"}, std::pair{"--margin", "six"},
          std::pair{"--base", "0"}, std::pair{"--base", "nan"}}) {
        CAPTURE(option);
        CAPTURE(value);
        const auto bad = runPlatefit({"template", "--plan", plan.string(), "--out", out, option, value});
        CHECK(bad.code == ExitUsage);
        CHECK(contains(bad.err, option));
    }
    CHECK(runPlatefit({"template", "--plan", plan.string()}).code == ExitUsage);
    CHECK(runPlatefit({"template", "--out", out}).code == ExitUsage);

    const auto overBone =
        runPlatefit({"template", "--plan", plan.string(), "--out", (folder / "sphere.stl").string()});
    CHECK(overBone.code == ExitBadInput);
    CHECK(contains(overBone.err, "sphere.stl"));

    const auto noneKept = writeSpherePlan(test::cliFolder("template_none_kept"), false);
    const auto notKept = runPlatefit({"template", "--plan", noneKept.string(), "--out", out});
    CHECK(notKept.code == ExitBadInput);
    CHECK(contains(notKept.err, "no kept plate"));

    const auto noBone = folder / "no_bone";
    std::filesystem::create_directories(noBone);
    std::filesystem::copy_file(plan, noBone / "plan.json");
    std::ofstream(noBone / "sphere.stl") << "not an stl";
    const auto unreadable =
        runPlatefit({"template", "--plan", (noBone / "plan.json").string(), "--out", out});
    CHECK(unreadable.code == ExitBadInput);
    CHECK(contains(unreadable.err, "sphere.stl"));
    CHECK_FALSE(std::filesystem::exists(out));
}

TEST_CASE("PrusaSlicer slices a template (when it is installed)")
{
    if (std::system("command -v prusa-slicer > /dev/null 2>&1") != 0) {
        MESSAGE("skipped: prusa-slicer is not installed");
        return;
    }
    const auto folder = test::cliFolder("template_prusa");
    const auto plan = writeSpherePlan(folder);
    const auto out = folder / "t.stl";
    const auto run = runPlatefit({"template", "--plan", plan.string(), "--out", out.string(), "--separate"});
    REQUIRE_MESSAGE(run.code == ExitOk, run.err);
    const auto gcode = folder / "t_1.gcode";
    const std::string command = "prusa-slicer --export-gcode --output '" + gcode.string() + "' '" +
                                (folder / "t_1.stl").string() + "' > '" + (folder / "prusa.log").string() +
                                "' 2>&1";
    CHECK(std::system(command.c_str()) == 0);
    std::ifstream sliced(gcode);
    REQUIRE(sliced);
    const std::string text((std::istreambuf_iterator<char>(sliced)), std::istreambuf_iterator<char>());
    CHECK(contains(text, "estimated printing time"));
}
