// The report's edges: a plate that cannot be built (exit 4, named, the others
// reported), a bad plan or an unwritable report (exit 3, the file named),
// usage (exit 2), a bone changed since the plan was saved, and no EGL (the
// report without pictures, saying why, exit 0). The whole program's help lists it.
#include <doctest/doctest.h>

#include <array>

#include "planning/pipeline/exit_codes.h"
#include "report/report_checks.h"
#include "report/report_command.h"
#include "support/synthetic_surfaces.h"
#include "support/test_files.h"

using namespace platefit;
using test::contains;

TEST_CASE("a plate that cannot be built is named with why, the others are reported, exit 4")
{
    const auto folder = test::scratchDir("report/partial");
    const auto plan = test::writePlan(folder, test::sphereMesh(50.0f, 5),
                                      {test::plannedPlate("M-4322", {0, 0, 50}, {1, 0, 0}),
                                       test::plannedPlate("M-0000", {0, 0, -50}, {1, 0, 0}),
                                       test::plannedPlate("M-4138", {50, 0, 0}, {0, 0, 1})});
    const auto run = test::runReport(plan, folder / "report.md");
    CHECK(run.code == ExitPlacementFailed);
    CHECK(contains(run.err, "plate 2 (M-0000)"));
    CHECK(contains(run.err, "1 of 3 plates could not be built"));
    const std::string markdown = test::readText(folder / "report.md");
    const std::string failed = test::plateSection(markdown, 2);
    CHECK(contains(failed, "## Plate 2: M-0000, could not be built"));
    CHECK(contains(failed, "**Not built:** "));
    CHECK(contains(failed, "M-0000"));
    CHECK(contains(test::plateSection(markdown, 1), "## Plate 1: M-4322, fits"));
    CHECK(contains(test::plateSection(markdown, 3), "## Plate 3: M-4138, fits"));
    CHECK(std::filesystem::exists(folder / "report_1_M-4322.png"));
    CHECK_FALSE(std::filesystem::exists(folder / "report_2_M-0000.png"));
    CHECK(std::filesystem::exists(folder / "report_3_M-4138.png"));
    const auto summary = test::tableRows(markdown, "Plate");
    REQUIRE(summary.size() == 3);
    CHECK(summary[1][2] == "**could not be built**");
}

TEST_CASE("a bad plan, a missing bone or an unwritable report: exit 3, the file named; usage: exit 2")
{
    const auto folder = test::scratchDir("report/inputs");
    test::writeBytes(folder / "broken.json", "{\"version\": ");
    const auto broken = test::runReport(folder / "broken.json", folder / "a.md");
    CHECK(broken.code == ExitBadInput);
    CHECK(contains(broken.err, "broken.json"));
    CHECK_FALSE(std::filesystem::exists(folder / "a.md"));

    const auto absent = test::runReport(folder / "absent.json", folder / "b.md");
    CHECK(absent.code == ExitBadInput);
    CHECK(contains(absent.err, "absent.json"));

    const auto plan = test::writePlan(folder, test::sphereMesh(50.0f, 4),
                                      {test::plannedPlate("M-4138", {0, 0, 50}, {1, 0, 0})});
    const auto unwritable = test::runReport(plan, folder / "no such folder" / "c.md");
    CHECK(unwritable.code == ExitBadInput);
    CHECK(contains(unwritable.err, "no such folder"));

    std::filesystem::remove(folder / "bone.stl");
    const auto noBone = test::runReport(plan, folder / "d.md");
    CHECK(noBone.code == ExitBadInput);
    CHECK(contains(noBone.err, "bone.stl"));

    const std::array table{reportSubcommand()};
    const auto usage = test::runPlatefit({"report", "--plan", plan.string()}, table);
    CHECK(usage.code == ExitUsage);
    CHECK(contains(usage.err, "missing --out"));
}

TEST_CASE("a bone changed since the plan was saved is a warning at the top of the report")
{
    const auto folder = test::scratchDir("report/changed");
    const auto plan = test::writePlan(folder, test::sphereMesh(50.0f, 5),
                                      {test::plannedPlate("M-4138", {0, 0, 50}, {1, 0, 0})});
    test::writeMeshFile(test::sphereMesh(50.0f, 4), folder / "bone.stl");
    const auto run = test::runReport(plan, folder / "report.md");
    CHECK(run.code == ExitOk);
    CHECK(contains(run.err, "has changed since the plan was saved"));
    const std::string markdown = test::readText(folder / "report.md");
    CHECK(contains(markdown, "> **Warning:** '"));
    CHECK(contains(markdown, "has changed since the plan was saved"));
    CHECK(contains(test::rowValue(markdown, "Contents"), "changed since the plan was saved"));
    CHECK(markdown.find("> **Warning:**") < markdown.find("## Plate 1"));
}

TEST_CASE("with no EGL driver the report is written without pictures and says why, exit 0")
{
    const auto folder = test::scratchDir("report/no_egl");
    const auto plan = test::writePlan(folder, test::sphereMesh(50.0f, 5),
                                      {test::plannedPlate("M-4138", {0, 0, 50}, {1, 0, 0})});
    // glvnd finds no vendor library: no EGL driver at all, as on a machine without libegl-mesa0.
    const auto run =
        test::runProgram("__EGL_VENDOR_LIBRARY_FILENAMES=/nonexistent/egl_vendor.json",
                         {"report", "--plan", plan.string(), "--out", (folder / "report.md").string()});
    CHECK(run.code == ExitOk);
    CHECK(contains(run.err, "warning: no pictures: no EGL driver offers Mesa's surfaceless platform"));
    CHECK_FALSE(std::filesystem::exists(folder / "report_1_M-4138.png"));
    const std::string markdown = test::readText(folder / "report.md");
    CHECK(contains(markdown, "> **Warning:** no pictures: no EGL driver"));
    CHECK_FALSE(contains(markdown, "!["));
    CHECK(contains(test::plateSection(markdown, 1), "| Verdict | **fits** |"));
}

TEST_CASE("platefit --help lists report, and report --help gives its usage")
{
    const auto help = test::runProgram("", {"--help"});
    CHECK(help.code == ExitOk);
    CHECK(contains(help.out, "  report "));
    const auto usage = test::runProgram("", {"report", "--help"});
    CHECK(usage.code == ExitOk);
    CHECK(contains(usage.out, "usage: platefit report --plan PLAN.json --out REPORT.md"));
    CHECK(test::runProgram("", {"help", "report"}).out == usage.out);
}

TEST_CASE("an older plan on a RAS volume is moved into LPS, and the report says so and how the bone was read")
{
    const auto folder = test::scratchDir("report/old_plan");
    // A ball of radius 14 mm in a NRRD whose space is RAS: x and y change sign on reading.
    std::string nrrd =
        "NRRD0004\ntype: uchar\ndimension: 3\nspace: right-anterior-superior\nsizes: 40 40 40\n"
        "space directions: (1,0,0) (0,1,0) (0,0,1)\nspace origin: (-19.5,-19.5,-19.5)\n"
        "encoding: raw\n\n";
    for (int k = 0; k < 40; ++k) {
        for (int j = 0; j < 40; ++j) {
            for (int i = 0; i < 40; ++i) {
                const glm::vec3 p = glm::vec3(i, j, k) - glm::vec3(19.5f);
                nrrd += static_cast<char>(glm::length(p) < 14.0f ? 200 : 0);
            }
        }
    }
    test::writeBytes(folder / "ball.nrrd", nrrd);
    // Saved before plans recorded their frame: the centre in the file's RAS numbers.
    test::writeBytes(folder / "old.json", R"({"version": 1, "mesh": {"path": "ball.nrrd", "iso": 100},
        "plates": [{"article": "M-4138", "center": [-14, 0, 0], "direction": [0, 0, 1], "kept": true}]})");
    const auto run = test::runReport(folder / "old.json", folder / "report.md");
    REQUIRE_MESSAGE(run.code == ExitOk, run.err);
    CHECK(contains(run.err, "its plates were moved from the file's frame into LPS"));
    const std::string markdown = test::readText(folder / "report.md");
    CHECK(contains(markdown, "> **Warning:** the plan was saved before platefit read 'ball.nrrd' in LPS"));
    CHECK(
        contains(test::rowValue(markdown, "Read as"), "CT volume, its isosurface at the bone threshold 100"));
    CHECK(contains(test::rowValue(markdown, "Note"), "orientation: NRRD space"));
    CHECK(contains(test::rowValue(markdown, "Contents"), "not checked"));
    // In LPS the plate sits on the patient's left (+x), where it was planned.
    const glm::vec3 centre = test::pointIn(test::rowValue(test::plateSection(markdown, 1), "Centre"));
    CHECK(glm::distance(centre, glm::vec3(14, 0, 0)) < 0.6f);
}
