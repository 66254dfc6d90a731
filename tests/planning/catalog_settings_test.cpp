// The catalog-wide settings of plates.json: the shipped values (stated in the
// file, not left to code defaults), the defaults an older catalog gets, and the
// range checks of every number.
#include <doctest/doctest.h>

#include <fstream>
#include <iterator>

#include <nlohmann/json.hpp>

#include "planning/catalog/catalog.h"
#include "planning/catalog/detail/catalog_io.h"

using namespace platefit;

namespace {

// One plate with the built-in ring dimensions, and `extra` (top-level fields, a
// leading comma) and `plateExtra` (fields of the plate, a leading comma).
std::string catalogText(const std::string& extra, const std::string& plateExtra = "")
{
    return R"({"format_version": 1)" + extra + R"(, "plates": [{"article": "X-1", "description": "test",
      "pitches": [6.0], "thickness": 1.0, "ring_outer_diameter": 5.0, "hole_diameter": 2.1,
      "countersink_diameter": 3.6, "bar_width": 2.0)" +
           plateExtra + "}]}";
}

nlohmann::json shippedCatalogJson()
{
    std::ifstream file(std::string(PLATEFIT_SOURCE_DIR) + "/rings/plates.json");
    REQUIRE(file);
    return nlohmann::json::parse(std::string{std::istreambuf_iterator<char>(file), {}});
}

} // namespace

TEST_CASE("the built-in catalog states the path, fit and screw settings of the design")
{
    const Catalog catalog = Catalog::builtin().value();
    CHECK(catalog.path().maxSpan == doctest::Approx(10.0f));
    const FitThresholds& fit = catalog.fit();
    CHECK(fit.fitsMaxGap == doctest::Approx(1.5f));
    CHECK(fit.fitsMaxBendDeg == doctest::Approx(15.0f));
    CHECK(fit.failBendDeg == doctest::Approx(45.0f));
    CHECK(fit.failPenetration == doctest::Approx(0.3f));
    CHECK(fit.screwBoneMargin == doctest::Approx(0.5f));
    // Miniplates take two screws in each fragment, none within 2 mm of the fracture.
    CHECK(fit.minScrewsPerSide == 2);
    CHECK(fit.minHoleToFracture == doctest::Approx(2.0f));
    for (const PlateSpec& plate : catalog.plates()) {
        CAPTURE(plate.id);
        CHECK(plate.system.name == "Modus 2.0");
        CHECK(plate.system.screwDiameter == doctest::Approx(2.0f));
        CHECK(plate.system.screwLengths == std::vector<float>{4.0f, 5.0f, 6.0f, 7.0f, 8.0f});
        CHECK(plate.system.minBendRadius == doctest::Approx(3.0f));
    }
    // The thresholds are the catalog's, so the shipped file names every one of
    // them rather than leaving them to the code's fallbacks.
    const nlohmann::json shipped = shippedCatalogJson();
    CHECK(shipped["path"].contains("max_span_mm"));
    for (const char* key : {"fits_max_gap_mm", "fits_max_bend_deg", "fits_max_penetration_mm",
                            "fail_bend_deg", "fail_penetration_mm", "hole_max_gap_mm", "screw_bone_margin_mm",
                            "min_screws_per_side", "min_hole_to_fracture_mm"}) {
        CAPTURE(key);
        CHECK(shipped["fit"].contains(key));
    }
    for (const char* key : {"name", "screw_diameter_mm", "screw_lengths_mm", "min_bend_radius_mm"}) {
        CAPTURE(key);
        CHECK(shipped["systems"][0].contains(key));
    }
    for (const auto& plate : shipped["plates"]) {
        CHECK(plate["system"] == "Modus 2.0");
    }
}

TEST_CASE("the middle of a plate is the middle of the bridge at its centre")
{
    const Catalog catalog = Catalog::builtin().value();
    CHECK(catalog.find("M-4138")->middleOffset() == doctest::Approx(0.0f));
    CHECK(catalog.find("M-4320")->middleOffset() == doctest::Approx(0.0f));
    CHECK(catalog.find("M-4322")->middleOffset() == doctest::Approx(0.0f));
    PlateSpec odd; // holes at -6, 0, 6: the middle hole is at the centre, the bridge after it is the middle
    odd.pitches = {6.0f, 6.0f};
    CHECK(odd.middleOffset() == doctest::Approx(3.0f));
    PlateSpec uneven; // holes at -7.5, -0.5, 7.5: the centre is on the second bridge
    uneven.pitches = {7.0f, 8.0f};
    CHECK(uneven.middleOffset() == doctest::Approx(3.5f));
}

TEST_CASE("a catalog without the settings reads with the defaults; every number is range-checked")
{
    Expected<ParsedCatalog> plain = parseCatalog(catalogText(""), "old.json");
    REQUIRE_MESSAGE(plain.ok(), plain.error());
    CHECK(plain->settings.path.maxSpan == doctest::Approx(10.0f));
    CHECK(plain->settings.fit.fitsMaxGap == doctest::Approx(1.5f));
    CHECK(plain->settings.fit.minScrewsPerSide == 2);
    CHECK(plain->settings.fit.minHoleToFracture == doctest::Approx(2.0f));
    CHECK(plain->plates[0].system.screwLengths.size() == 5);

    Expected<ParsedCatalog> custom =
        parseCatalog(catalogText(R"(, "path": {"max_span_mm": 4}, "fit": {"fits_max_gap_mm": 1.0},
        "systems": [{"name": "S", "screw_lengths_mm": [3, 9], "min_bend_radius_mm": 5}])",
                                 R"(, "system": "S")"),
                     "custom.json");
    REQUIRE_MESSAGE(custom.ok(), custom.error());
    CHECK(custom->settings.path.maxSpan == doctest::Approx(4.0f));
    CHECK(custom->settings.fit.fitsMaxGap == doctest::Approx(1.0f));
    CHECK(custom->settings.fit.failBendDeg == doctest::Approx(45.0f));
    CHECK(custom->settings.fit.minScrewsPerSide == 2);

    Expected<ParsedCatalog> fracture =
        parseCatalog(catalogText(R"(, "fit": {"min_screws_per_side": 3, "min_hole_to_fracture_mm": 1.5})"),
                     "fracture.json");
    REQUIRE(fracture.ok());
    CHECK(fracture->settings.fit.minScrewsPerSide == 3);
    CHECK(fracture->settings.fit.minHoleToFracture == doctest::Approx(1.5f));
    CHECK(custom->plates[0].system.name == "S");
    CHECK(custom->plates[0].system.screwLengths == std::vector<float>{3.0f, 9.0f});
    CHECK(custom->plates[0].system.minBendRadius == doctest::Approx(5.0f));

    const struct {
        std::string text;
        const char* problem;
    } cases[] = {
        {catalogText(R"(, "path": {"max_span_mm": -1})"),
         "'max_span_mm' must be a number from 0 to 50, got -1"},
        {catalogText(R"(, "path": {"max_span_mm": "far"})"), "'max_span_mm' must be a number"},
        {catalogText(R"(, "path": 3)"), "'path' must be an object"},
        {catalogText(R"(, "fit": {"fits_max_bend_deg": 200})"),
         "'fits_max_bend_deg' must be a number from 0 to 180"},
        {catalogText(R"(, "fit": {"fits_max_bend_deg": 50})"), "at least its fits_* limit"},
        {catalogText(R"(, "fit": {"fail_penetration_mm": 0.01})"), "at least its fits_* limit"},
        {catalogText(R"(, "fit": {"min_screws_per_side": 2.5})"),
         "'min_screws_per_side' must be a whole number, got 2.5"},
        {catalogText(R"(, "fit": {"min_screws_per_side": 11})"),
         "'min_screws_per_side' must be a number from 0 to 10, got 11"},
        {catalogText(R"(, "fit": {"min_screws_per_side": "two"})"), "'min_screws_per_side' must be a number"},
        {catalogText(R"(, "fit": {"min_hole_to_fracture_mm": -1})"),
         "'min_hole_to_fracture_mm' must be a number from 0 to 20, got -1"},
        {catalogText(R"(, "systems": [{"name": "S", "min_bend_radius_mm": 0.1}])"),
         "'min_bend_radius_mm' must be a number from 0.5 to 50"},
        {catalogText(R"(, "systems": [{"name": "S", "screw_lengths_mm": [6, 4]}])"), "ascending order"},
        {catalogText(R"(, "systems": [{"name": "S", "screw_lengths_mm": []}])"), "non-empty list"},
        {catalogText(R"(, "systems": [{"screw_lengths_mm": [4]}])"), "non-empty 'name'"},
        {catalogText(R"(, "systems": [{"name": "S"}, {"name": "S"}])"), "listed twice"},
        {catalogText(R"(, "systems": [{"name": "S"}, {"name": "T"}])"), "'system' must name one"},
        {catalogText(R"(, "systems": [{"name": "S"}])", R"(, "system": "T")"), "\"T\" is not among"},
    };
    for (const auto& c : cases) {
        CAPTURE(c.text);
        Expected<ParsedCatalog> parsed = parseCatalog(c.text, "bad.json");
        REQUIRE_FALSE(parsed.ok());
        CHECK(parsed.error().find("bad.json") != std::string::npos);
        CHECK_MESSAGE(parsed.error().find(c.problem) != std::string::npos, parsed.error());
    }
}
