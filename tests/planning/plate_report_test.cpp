// The plate report: exactly the names the issue gives, values that are the
// plate's, and every field kept (empty) for a plate that could not be built.
#include <doctest/doctest.h>

#include <set>

#include "planning/baseline_checks.h"
#include "planning/pipeline/plate_report.h"
#include "planning/plate_checks.h"
#include "support/synthetic_surfaces.h"

using namespace platefit;

namespace {

std::set<std::string> keysOf(const nlohmann::json& object)
{
    std::set<std::string> keys;
    for (const auto& [key, value] : object.items()) {
        keys.insert(key);
    }
    return keys;
}

const std::set<std::string> kPlateKeys{
    "article", "center",  "normal", "direction", "angle_deg", "method", "accuracy",   "shift_mm",  "baseline",
    "rings",   "bridges", "spans",  "fit",       "triangles", "closed", "volume_mm3", "timings_ms"};

} // namespace

TEST_CASE("a plate's report names every measure as the issue does")
{
    const auto slot = test::surfaceOf(test::slotPlaneMesh(100.0f, 1.5f, 0.5f));
    const PlannedPlate planned{"M-4320", {5.0f, 0.0f, 0.0f}, {1, 0, 0}, {}, BaselineMethod::Walk, 1.0f, true};
    const PlateGeometry geometry =
        computePlate(*slot, test::builtinCatalog(), planned, PlateRequest{true, true});
    REQUIRE_MESSAGE(geometry.problem.empty(), geometry.problem);
    const nlohmann::json report = plateReport(planned, geometry);

    CHECK(keysOf(report) == kPlateKeys);
    CHECK(report["article"] == "M-4320");
    CHECK(report["method"] == "walk");
    CHECK(report["shift_mm"].get<float>() == doctest::Approx(geometry.shift));
    CHECK(report["baseline"].size() == geometry.baseline.samples.size());
    CHECK(keysOf(report["timings_ms"]) ==
          std::set<std::string>{"snap", "baseline", "implant", "invariants", "fit"});
    CHECK(report["timings_ms"]["fit"].get<double>() > 0.0);

    REQUIRE(report["rings"].size() == 4);
    for (std::size_t i = 0; i < 4; ++i) {
        const auto& ring = report["rings"][i];
        CHECK(keysOf(ring) == std::set<std::string>{"center", "normal", "screw_axis", "s", "on_bone",
                                                    "gap_mm", "bone_thickness_mm", "screw_mm"});
        CHECK(ring["on_bone"] == geometry.fit->rings[i].onBone);
        // An open sheet never lets the screw axis out again: bone "thicker" than measured, the longest screw.
        CHECK(ring["bone_thickness_mm"].get<float>() == doctest::Approx(kBoneThicknessCap));
        CHECK(ring["screw_mm"].get<float>() == doctest::Approx(8.0f));
        CHECK(ring["center"][0].get<float>() == doctest::Approx(geometry.implant->rings[i].centre.x));
    }
    REQUIRE(report["bridges"].size() == 3);
    CHECK(keysOf(report["bridges"][1]) ==
          std::set<std::string>{"between", "bend_deg", "inplane_deg", "twist_deg"});
    // The second bar joins holes 2 and 3 (numbered from 1).
    CHECK(report["bridges"][1]["between"] == nlohmann::json::array({2, 3}));
    REQUIRE(report["spans"].size() == 1);
    CHECK(report["spans"][0]["from_s"].get<float>() < report["spans"][0]["to_s"].get<float>());
    CHECK(keysOf(report["fit"]) == std::set<std::string>{"max_gap_mm", "mean_gap_mm", "max_penetration_mm",
                                                         "area_within_0_5mm", "area_within_1_5mm", "verdict",
                                                         "reasons"});
    CHECK(report["fit"]["verdict"] == verdictName(geometry.fit->verdict));
    CHECK(report["fit"]["reasons"].size() == geometry.fit->reasons.size());
    CHECK(report["closed"] == true);
    CHECK(report["triangles"].get<std::size_t>() == geometry.implant->shell.triangles.size());
    CHECK(report["volume_mm3"].get<double>() > 0.0);

    // Centred on a plane with no gap: a warning, and the plate as placed.
    const auto plane = test::surfaceOf(test::planeMesh(100.0f, 1.0f));
    const nlohmann::json warned =
        plateReport(planned, computePlate(*plane, test::builtinCatalog(), planned, PlateRequest{true, true}));
    CHECK(warned["warning"] == "no gap under the plate");
}

TEST_CASE("a plate that could not be built keeps every field, empty, and says why")
{
    const auto holed = test::surfaceOf(test::planeWithHoleMesh(100.0f, 8.0f, 1.0f));
    const PlannedPlate planned{"M-4322", {11.0f, 0.0f, 0.0f}, {1, 0, 0}, {}, BaselineMethod::Walk, 1.0f,
                               true};
    const nlohmann::json report =
        plateReport(planned, computePlate(*holed, test::builtinCatalog(), planned, true));
    std::set<std::string> keys = kPlateKeys;
    keys.insert("problem");
    CHECK(keysOf(report) == keys);
    CHECK(report["problem"].get<std::string>().find("surface ends") != std::string::npos);
    CHECK(report["rings"].empty());
    CHECK(report["bridges"].empty());
    CHECK(report["fit"].is_null());
    CHECK(report["triangles"] == 0);
    CHECK(report["closed"] == false);
    CHECK(report["volume_mm3"] == 0.0);
}
