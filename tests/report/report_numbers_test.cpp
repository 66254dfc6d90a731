// The report's numbers are the geometry's: on a sphere, a slab and a slotted
// plane, what the Markdown says of each plate (verdict, gaps, bends, hole
// positions, bone and screws, spans; a fracture line and the holes on each
// side of it) is checked against what the shape gives analytically, never
// against what the report code computed.
#include <doctest/doctest.h>

#include <cmath>

#include "planning/catalog/catalog.h"
#include "planning/fit/plate_fit.h"
#include "planning/pipeline/exit_codes.h"
#include "report/report_checks.h"
#include "support/synthetic_surfaces.h"
#include "support/test_files.h"

using namespace platefit;

namespace {

// The report of one plate on a bone, and its section.
struct OnePlate {
    test::CliRun run;
    std::string markdown;
    std::string section;
};

OnePlate reportOf(const std::string& name, const TriMesh& bone, const PlannedPlate& planned)
{
    const auto folder = test::scratchDir("report/" + name);
    const auto plan = test::writePlan(folder, bone, {planned});
    OnePlate result;
    result.run = test::runReport(plan, folder / "report.md");
    result.markdown = test::readText(folder / "report.md");
    result.section = test::plateSection(result.markdown, 1);
    return result;
}

} // namespace

TEST_CASE(
    "sphere: the plate fits, each bridge bends pitch / R, every hole on the sphere takes the longest screw")
{
    const float R = 50.0f;
    const Catalog catalog = Catalog::builtin().value();
    const PlateSpec& plate = *catalog.find("M-4322");
    const auto report =
        reportOf("sphere", test::sphereMesh(R, 6), test::plannedPlate("M-4322", {0, 0, R}, {1, 0, 0}));
    REQUIRE_MESSAGE(report.run.code == ExitOk, report.run.err);
    REQUIRE_FALSE(report.section.empty());
    CHECK(test::contains(report.section, "## Plate 1: M-4322, fits"));
    CHECK(test::rowValue(report.section, "Verdict") == "**fits**");
    CHECK(test::pointIn(test::rowValue(report.section, "Centre")) == glm::vec3(0, 0, R));

    // A flat ring touching a sphere at its hole stands off farthest at its
    // port's outer corners, r^2 + (w/2)^2 over 2R; its rim at r^2 / 2R.
    const float r = 0.5f * plate.ringOuterDiameter;
    const float w = 0.5f * plate.barWidth;
    const float largest = test::leadingNumber(test::rowValue(report.section, "Gap, largest"));
    CHECK(largest >= r * r / (2.0f * R) - 0.02f);
    CHECK(largest <= (r * r + w * w) / (2.0f * R) + 0.02f);
    CHECK(test::leadingNumber(test::rowValue(report.section, "Gap, mean")) <= largest);
    CHECK(test::rowValue(report.section, "Underside within 0.5 mm of the bone") == "100.0 %");
    CHECK(test::rowValue(report.section, "Spans (no bone under the plate)") == "none");

    const auto bridges = test::tableRows(report.section, "Bridge");
    REQUIRE(bridges.size() == plate.pitches.size());
    for (std::size_t i = 0; i < bridges.size(); ++i) {
        CAPTURE(i);
        CHECK(bridges[i][1] == std::to_string(i + 1) + "–" + std::to_string(i + 2));
        CHECK(std::abs(test::leadingNumber(bridges[i][2]) - glm::degrees(plate.pitches[i] / R)) < 0.5f);
        CHECK(test::leadingNumber(bridges[i][3]) < 0.5f); // no twist
    }

    // Hole i lies on the great circle through the top along +x, at its arc length s_i from the centre.
    const auto holes = test::tableRows(report.section, "Hole");
    const std::vector<float> offsets = plate.holeOffsets();
    REQUIRE(holes.size() == offsets.size());
    for (std::size_t i = 0; i < holes.size(); ++i) {
        CAPTURE(i);
        const glm::vec3 expected(R * std::sin(offsets[i] / R), 0.0f, R * std::cos(offsets[i] / R));
        CHECK(glm::distance(test::pointIn(holes[i][1]), expected) < 0.1f);
        CHECK(test::leadingNumber(holes[i][2]) < 0.015f);
        CHECK(holes[i][3] == "20 mm or more"); // a solid ball: 2R of bone along the screw
        CHECK(holes[i][4] == "8 mm");
    }
}

TEST_CASE("slab: every hole sees the slab's thickness and takes the longest screw that stays inside")
{
    const float t = 6.0f;
    const Catalog catalog = Catalog::builtin().value();
    const PlateSpec& plate = *catalog.find("M-4138");
    const auto report = reportOf("slab", test::gridBoxMesh({-40, -20, -t}, {40, 20, 0}, 0.5f),
                                 test::plannedPlate("M-4138", {0, 0, 0}, {1, 0, 0}));
    REQUIRE_MESSAGE(report.run.code == ExitOk, report.run.err);
    CHECK(test::rowValue(report.section, "Verdict") == "**fits**");
    CHECK(test::leadingNumber(test::rowValue(report.section, "Gap, largest")) < 0.015f);
    float longest = 0.0f;
    for (const float length : plate.system.screwLengths) {
        if (length <= t - catalog.fit().screwBoneMargin) {
            longest = length;
        }
    }
    const auto holes = test::tableRows(report.section, "Hole");
    REQUIRE(holes.size() == 4);
    for (std::size_t i = 0; i < holes.size(); ++i) {
        CAPTURE(i);
        CHECK(glm::distance(test::pointIn(holes[i][1]), glm::vec3(plate.holeOffsets()[i], 0, 0)) < 0.02f);
        CHECK(std::abs(test::leadingNumber(holes[i][3]) - t) < 0.05f);
        CHECK(test::leadingNumber(holes[i][4]) == doctest::Approx(longest));
    }
    for (const auto& bridge : test::tableRows(report.section, "Bridge")) {
        CHECK(test::leadingNumber(bridge[2]) < 0.1f); // flat
    }
}

TEST_CASE("slot: the hole over a 3 mm slot has no bone, the span is reported, and the plate does not fit")
{
    // Centred 3 mm beside the slot, the M-4322's third hole (3 mm before the centre) is over its middle.
    const auto report = reportOf("slot", test::slotPlaneMesh(100.0f, 1.5f, 0.5f),
                                 test::plannedPlate("M-4322", {3, 0, 0}, {1, 0, 0}));
    REQUIRE_MESSAGE(report.run.code == ExitOk, report.run.err);
    CHECK(test::contains(report.section, "## Plate 1: M-4322, does not fit"));
    const std::string verdict = test::rowValue(report.section, "Verdict");
    CHECK(verdict.starts_with("**does not fit**: "));
    CHECK(test::contains(verdict, "hole 3 has no bone under it"));
    const std::string spans = test::rowValue(report.section, "Spans (no bone under the plate)");
    CHECK(std::abs(test::leadingNumber(spans) - 3.0f) < 0.1f);
    const auto holes = test::tableRows(report.section, "Hole");
    REQUIRE(holes.size() == 6);
    for (std::size_t i = 0; i < holes.size(); ++i) {
        CAPTURE(i);
        CHECK((holes[i][4] == "no bone") == (i == 2));
    }
}

TEST_CASE("fracture: the report lists the plan's line, and the plate's holes on bone each side of it")
{
    // A straight line along +y on a slab's top (normal +z): its left, N x T, is -x.
    const auto folder = test::scratchDir("report/fracture");
    const auto path = test::writePlan(folder, test::gridBoxMesh({-40, -20, -6}, {40, 20, 0}, 0.5f),
                                      {test::plannedPlate("M-4138", {-4, 0, 0}, {1, 0, 0})});
    auto plan = loadPlan(path);
    REQUIRE(plan.ok());
    plan->fractures = {PlannedFracture{{{0, -15, 0}, {0, 15, 0}}}};
    plan->plates[0].across = 0;
    REQUIRE(savePlan(*plan, path).ok());
    const auto run = test::runReport(path, folder / "report.md");
    REQUIRE_MESSAGE(run.code == ExitOk, run.err);
    const std::string markdown = test::readText(folder / "report.md");

    const auto lines = test::tableRows(markdown, "Line");
    REQUIRE(lines.size() == 1);
    CHECK(lines[0][1] == "2");
    CHECK(test::pointIn(lines[0][2]) == glm::vec3(0, -15, 0));
    CHECK(test::pointIn(lines[0][3]) == glm::vec3(0, 15, 0));
    CHECK(test::leadingNumber(lines[0][4]) == doctest::Approx(30.0f).epsilon(0.01));
    // Holes 6 mm apart about x = -4: at -13, -7 and -1 left of the line, at 5 right of it.
    const std::string section = test::plateSection(markdown, 1);
    CHECK(test::rowValue(section, "Holes on bone each side of fracture 1") == "3 left, 1 right");
}
