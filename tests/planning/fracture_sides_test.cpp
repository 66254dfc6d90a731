// Screws per fragment: a plate across a fracture line counts its holes on bone
// on each side of it, names a side with too few, and a hole whose rim is too
// close to the line; the thresholds are the catalog's. On a plane with a 3 mm
// slot (the line drawn along its rim) and on a plane.
#include <doctest/doctest.h>

#include <cmath>

#include "planning/baseline_checks.h"
#include "planning/fit/detail/plate_verdict.h"
#include "planning/fracture/fracture_plates.h"
#include "planning/pipeline/plate_report.h"
#include "planning/plate_checks.h"
#include "support/synthetic_surfaces.h"

using namespace platefit;

namespace {

constexpr float kSlotHalfWidth = 1.5f;
constexpr float kHoleRadius = 1.05f; // the catalog's 2.1 mm holes

// Along +Y with the bone's normal +Z: its left is -X.
std::vector<FractureLine> lineAlongY(const Surface& surface, float x)
{
    Expected<FractureLine> line = traceFracture(surface, {{x, -20, 0}, {x, 0, 0}, {x, 20, 0}}, 10.0f);
    REQUIRE_MESSAGE(line.ok(), (line.ok() ? "" : line.error()));
    CHECK(line->warnings.empty());
    return {std::move(*line)};
}

PlannedPlate plateAt(const std::string& article, float x)
{
    PlannedPlate plate{article, {x, 0, 0}, {1, 0, 0}, {}, BaselineMethod::Walk, 1.0f, false};
    plate.across = 0;
    return plate;
}

// The sides and rim distances a plate along X must have, from its rings'
// positions alone: left of a line x = lineX along +Y is x < lineX.
void checkSides(const PlateGeometry& geometry, float lineX, int left, int right)
{
    REQUIRE(geometry.fit->fracture);
    const FractureSides& sides = *geometry.fit->fracture;
    CHECK(sides.line == 0);
    CHECK(sides.left == left);
    CHECK(sides.right == right);
    const auto& rings = geometry.implant->rings;
    REQUIRE(sides.side.size() == rings.size());
    REQUIRE(sides.clearanceMm.size() == rings.size());
    for (std::size_t i = 0; i < rings.size(); ++i) {
        CAPTURE(i);
        CHECK(geometry.fit->rings[i].onBone);
        CHECK(sides.side[i] == (rings[i].centre.x < lineX ? 1 : -1));
        CHECK(sides.clearanceMm[i] ==
              doctest::Approx(std::abs(rings[i].centre.x - lineX) - kHoleRadius).epsilon(0.01));
    }
}

bool hasReason(const Fit& fit, const std::string& reason)
{
    return std::find(fit.reasons.begin(), fit.reasons.end(), reason) != fit.reasons.end();
}

} // namespace

TEST_CASE("slot: a 4-hole plate across the line, centred on the gap, has 2 screws in each fragment")
{
    const auto slot = test::surfaceOf(test::slotPlaneMesh(100.0f, kSlotHalfWidth, 0.5f));
    const auto lines = lineAlongY(*slot, -kSlotHalfWidth);
    // M-4320's long middle bar spans the slot with its holes 6 mm either side of
    // its middle: 4.5 mm and 7.5 mm from the line on the left rim.
    Expected<PlannedPlate> planned = plateAcross(plateAt("M-4320", 0.0f), lines[0], 0, glm::vec3(2, 3, 0));
    REQUIRE(planned.ok());
    const PlateGeometry longBar = test::buildAndCheck(*slot, *planned, true, &lines);
    CHECK(longBar.warning.empty());
    const float expected[] = {-12.0f, -6.0f, 6.0f, 12.0f};
    for (std::size_t i = 0; i < 4; ++i) {
        CHECK(std::abs(longBar.implant->rings[i].centre.x - expected[i]) < 0.1f);
    }
    checkSides(longBar, -kSlotHalfWidth, 2, 2);
    CHECK(longBar.fit->verdict == Verdict::Fits);
    CHECK(longBar.fit->reasons.empty());

    // M-4138's 6 mm pitch puts its second hole 1.5 mm from the line: its rim 0.45 mm.
    planned->id = "M-4138";
    const PlateGeometry shortBar = test::buildAndCheck(*slot, *planned, true, &lines);
    checkSides(shortBar, -kSlotHalfWidth, 2, 2);
    CHECK(shortBar.fit->verdict == Verdict::Check);
    REQUIRE(shortBar.fit->reasons.size() == 1);
    CHECK(shortBar.fit->reasons[0].rfind("hole 2 is 0.", 0) == 0);
    CHECK(shortBar.fit->reasons[0].find(" mm from fracture 1") != std::string::npos);
}

TEST_CASE("slot: shifted along its path, the plate has 1 screw on one side and 3 on the other")
{
    const auto slot = test::surfaceOf(test::slotPlaneMesh(100.0f, kSlotHalfWidth, 0.5f));
    const auto lines = lineAlongY(*slot, -kSlotHalfWidth);
    // Holes at -3, 3, 9 and 15 mm: one left of the line (its rim 0.45 mm from it), three right.
    const PlateGeometry geometry = test::buildAndCheck(*slot, plateAt("M-4138", 6.0f), false, &lines);
    checkSides(geometry, -kSlotHalfWidth, 1, 3);
    CHECK(geometry.fit->verdict == Verdict::Check);
    CHECK(hasReason(*geometry.fit, "1 screw left of fracture 1, needs 2"));
    CHECK(geometry.fit->reasons.size() == 2);
    CHECK(geometry.fit->reasons[1].rfind("hole 1 is 0.", 0) == 0);

    // Turned the other way the plate's holes count from the other end; the sides stay the line's.
    PlannedPlate turned = plateAt("M-4138", 6.0f);
    turned.direction = {-1, 0, 0};
    const PlateGeometry back = test::buildAndCheck(*slot, turned, false, &lines);
    CHECK(back.fit->fracture->left == 1);
    CHECK(back.fit->fracture->right == 3);
    CHECK(back.fit->fracture->side.back() == 1);
}

TEST_CASE("plane: a hole whose rim is 1.2 mm from the line is named; the limits are the catalog's")
{
    const auto plane = test::surfaceOf(test::planeMesh(100.0f, 1.0f));
    const auto lines = lineAlongY(*plane, 0.0f);
    // Holes at -8.25, -2.25, 3.75 and 9.75 mm: hole 2's rim 2.25 - 1.05 = 1.2 mm from the line.
    const PlateGeometry geometry = test::buildAndCheck(*plane, plateAt("M-4138", 0.75f), false, &lines);
    checkSides(geometry, 0.0f, 2, 2);
    CHECK(geometry.fit->verdict == Verdict::Check);
    CHECK(geometry.fit->reasons == std::vector<std::string>{"hole 2 is 1.2 mm from fracture 1"});

    // The report gives the holes on each side, [left, right].
    const nlohmann::json report = plateReport(plateAt("M-4138", 0.75f), geometry);
    CHECK(report["fit"]["holes_per_side"] == nlohmann::json::array({2, 2}));

    // A surgeon's catalog asking for 1 mm and three screws a side.
    FitThresholds other;
    other.minHoleToFracture = 1.0f;
    other.minScrewsPerSide = 3;
    Fit refit = *geometry.fit;
    applyVerdict(refit, other);
    CHECK(refit.reasons == std::vector<std::string>{"2 screws left of fracture 1, needs 3",
                                                    "2 screws right of fracture 1, needs 3"});
    other.minScrewsPerSide = 2;
    applyVerdict(refit, other);
    CHECK(refit.verdict == Verdict::Fits);

    // The line through a hole.
    const PlateGeometry through = test::buildAndCheck(*plane, plateAt("M-4138", 3.5f), false, &lines);
    CHECK(through.fit->fracture->clearanceMm[1] < 0.0f);
    CHECK(hasReason(*through.fit, "fracture 1 runs through hole 2"));
}

TEST_CASE("only a plate across a line has sides; one naming a line not given says its screws are not counted")
{
    const auto plane = test::surfaceOf(test::planeMesh(100.0f, 1.0f));
    const auto lines = lineAlongY(*plane, 0.0f);
    PlannedPlate free = plateAt("M-4138", 0.0f);
    free.across.reset();
    const PlateGeometry alone = test::buildAndCheck(*plane, free, false, &lines);
    CHECK_FALSE(alone.fit->fracture);
    CHECK_FALSE(plateReport(free, alone)["fit"].contains("holes_per_side"));

    PlannedPlate second = plateAt("M-4138", 0.0f);
    second.across = 1;
    const PlateGeometry missing = test::buildAndCheck(*plane, second, false, &lines);
    CHECK_FALSE(missing.fit->fracture);
    CHECK(missing.warning ==
          "fracture 2 is not among the plan's lines: the screws on each side of it are not counted");
    CHECK(test::buildAndCheck(*plane, plateAt("M-4138", 0.0f)).warning.find("fracture 1 is not among") == 0);
}
