// The report of a plan that moves a fragment of the bone lists it: which one,
// how far it moves and turns, from the motion the plan holds, and how it was
// placed (by hand, or aligned to the mirror with the RMS the plan keeps); and
// each plate's screws in each fragment.
#include <doctest/doctest.h>

#include <cmath>
#include <optional>

#include "report/report_checks.h"
#include "support/test_files.h"
#include "support/test_meshes.h"

namespace platefit {

TEST_CASE("the report lists the plan's moved fragments with how far they move and turn")
{
    const auto folder = test::scratchDir("report/fragments");
    const TriMesh bone =
        test::joinedMesh(test::boxMesh({0, 0, 0}, {60, 60, 10}), test::boxMesh({80, 0, 0}, {84, 4, 4}));
    const auto planPath =
        test::writePlan(folder, bone, {test::plannedPlate("M-4320", {30, 30, 10}, {1, 0, 0})});
    auto plan = loadPlan(planPath);
    REQUIRE(plan);
    // Turned 90 degrees about z about its centre (82, 2, 2), then moved by (-10, 0, 5): 11.18 mm.
    const RigidMotion motion = motionFromAngles({0.0, 0.0, 90.0}, {-10.0, 0.0, 5.0}, {82.0, 2.0, 2.0});
    for (const std::optional<double> aligned : {std::optional<double>(), std::optional<double>(0.25)}) {
        CAPTURE(aligned.has_value());
        plan->fragments = {{2, 12, motion, aligned}};
        REQUIRE(savePlan(*plan, planPath));
        const auto out = folder / "report.md";
        const auto run = test::runReport(planPath, out);
        REQUIRE_MESSAGE(run.code == 0, run.err);
        const std::string markdown = test::readText(out);
        CHECK(markdown.find("## Fragments moved") != std::string::npos);
        const auto rows = test::tableRows(markdown, "Fragment");
        REQUIRE(rows.size() == 1);
        REQUIRE(rows[0].size() == 5);
        CHECK(rows[0][0] == "2");
        CHECK(rows[0][1] == "12");
        CHECK(test::leadingNumber(rows[0][2]) == doctest::Approx(std::sqrt(125.0)).epsilon(0.001));
        CHECK(test::leadingNumber(rows[0][3]) == doctest::Approx(90.0));
        if (aligned) {
            CHECK(rows[0][4].rfind("aligned to the mirror, 0.25", 0) == 0);
        } else {
            CHECK(rows[0][4] == "by hand");
        }
        // The plate lies on the large box, fragment 1: its four holes all in it.
        CHECK(markdown.find("Screws per fragment") != std::string::npos);
        CHECK(markdown.find("4 in fragment 1") != std::string::npos);
    }
}

} // namespace platefit
