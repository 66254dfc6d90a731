// `platefit plates`: the catalog one plate per line, and as JSON that a
// program reads back into the same plates, layouts and dimensions.
#include <doctest/doctest.h>

#include <sstream>

#include "cli/cli.h"
#include "cli_runner.h"
#include "planning/catalog/catalog.h"

using namespace platefit;
using test::contains;
using test::runPlatefit;

TEST_CASE("plates prints the catalog, one plate per line")
{
    const auto run = runPlatefit({"plates"});
    REQUIRE(run.code == ExitOk);
    const Catalog catalog = Catalog::builtin().value();
    std::istringstream lines(run.out);
    std::string line;
    std::size_t count = 0;
    while (std::getline(lines, line)) {
        REQUIRE(count < catalog.plates().size());
        const PlateSpec& plate = catalog.plates()[count++];
        CAPTURE(line);
        std::istringstream words(line);
        std::string id, article, group, holesWord;
        int holes = 0;
        float length = 0.0f;
        words >> id >> article >> group >> holes >> holesWord >> length;
        CHECK(id == plate.id);
        CHECK(article == plate.article.value_or("\xE2\x80\x94")); // an em dash: no article yet
        CHECK(group == plate.group);
        CHECK(holes == plate.holes());
        CHECK(holesWord == "holes");
        CHECK(length == doctest::Approx(plate.overallLength()).epsilon(0.01));
        CHECK(contains(line, plate.description));
        CHECK(contains(line, plate.straight() ? "pitches " : " bars"));
    }
    CHECK(count == catalog.plates().size());
    CHECK(contains(run.out, "pitches 6,12,6"));
    CHECK(contains(run.out, "1 node, 4 bars")); // X4
    CHECK(runPlatefit({"plates", "--extra"}).code == ExitUsage);
    CHECK(contains(runPlatefit({"plates", "--help"}).out, "--json"));
}

TEST_CASE("plates --json is the catalog: ids, articles, groups, layouts and dimensions")
{
    const auto run = runPlatefit({"plates", "--json"});
    REQUIRE(run.code == ExitOk);
    CHECK(run.err.empty());
    const nlohmann::json document = nlohmann::json::parse(run.out);
    const Catalog catalog = Catalog::builtin().value();
    REQUIRE(document.is_object());
    REQUIRE(document["plates"].size() == catalog.plates().size());
    for (std::size_t i = 0; i < catalog.plates().size(); ++i) {
        const PlateSpec& plate = catalog.plates()[i];
        const nlohmann::json& entry = document["plates"][i];
        CAPTURE(plate.id);
        CHECK(entry["id"] == plate.id);
        if (plate.article) {
            CHECK(entry["article"] == *plate.article);
        } else {
            CHECK(entry["article"].is_null());
        }
        CHECK(entry["group"] == plate.group);
        CHECK(entry["description"] == plate.description);
        REQUIRE(entry["holes"].size() == plate.layout.holes.size());
        for (std::size_t h = 0; h < plate.layout.holes.size(); ++h) {
            CHECK(entry["holes"][h][0].get<float>() == plate.layout.holes[h].x);
            CHECK(entry["holes"][h][1].get<float>() == plate.layout.holes[h].y);
        }
        REQUIRE(entry["nodes"].size() == plate.layout.nodes.size());
        REQUIRE(entry["bars"].size() == plate.layout.bars.size());
        for (std::size_t b = 0; b < plate.layout.bars.size(); ++b) {
            CHECK(entry["bars"][b][0] == plate.layout.bars[b][0]);
            CHECK(entry["bars"][b][1] == plate.layout.bars[b][1]);
        }
        CHECK(entry.contains("pitches") == plate.straight());
        for (const char* key : {"thickness", "ring_outer_diameter", "hole_diameter", "countersink_diameter",
                                "bar_width", "overall_length_mm"}) {
            CAPTURE(key);
            CHECK(entry[key].is_number());
        }
        CHECK(entry["thickness"].get<float>() == plate.thickness);
        CHECK(entry["ring_outer_diameter"].get<float>() == plate.ringOuterDiameter);
        CHECK(entry["hole_diameter"].get<float>() == plate.holeDiameter);
        CHECK(entry["countersink_diameter"].get<float>() == plate.countersinkDiameter);
        CHECK(entry["bar_width"].get<float>() == plate.barWidth);
        CHECK(entry["system"] == plate.system.name);
        CHECK(entry["overall_length_mm"].get<float>() == doctest::Approx(plate.overallLength()));
    }
    // Numbers as the catalog writes them, not as the float nearest them prints.
    CHECK(contains(run.out, "4.2426,"));
    CHECK(contains(run.out, "\"hole_diameter\": 2.1,"));

    const auto byId = [&](const std::string& id) -> const nlohmann::json& {
        for (const nlohmann::json& entry : document["plates"]) {
            if (entry["id"] == id) {
                return entry;
            }
        }
        FAIL("no plate " << id);
        return document;
    };
    // X4: four holes at (+-5, +-3), one node at the centre, a bar from it to each hole.
    const nlohmann::json& x4 = byId("X4");
    CHECK(x4["holes"] == nlohmann::json::parse("[[5, 3], [-5, 3], [-5, -3], [5, -3]]"));
    CHECK(x4["nodes"] == nlohmann::json::parse("[[0, 0]]"));
    CHECK(x4["bars"] == nlohmann::json::parse("[[4, 0], [4, 1], [4, 2], [4, 3]]"));
    CHECK(x4["article"].is_null());
    CHECK(x4["group"] == "T/Y/X");
    // M-4322: six holes along x, 6 mm apart, centred; its pitches and 35 mm.
    const nlohmann::json& straight = byId("M-4322");
    CHECK(straight["article"] == "M-4322");
    CHECK(straight["group"] == "straight");
    REQUIRE(straight["holes"].size() == 6);
    for (std::size_t h = 0; h < 6; ++h) {
        CHECK(straight["holes"][h][0].get<double>() == doctest::Approx(-15.0 + 6.0 * double(h)));
        CHECK(straight["holes"][h][1].get<double>() == 0.0);
    }
    CHECK(straight["pitches"] == nlohmann::json::parse("[6, 6, 6, 6, 6]"));
    CHECK(straight["nodes"].empty());
    CHECK(straight["overall_length_mm"] == 35.0);
    CHECK(byId("orbit8")["group"] == "curved");
    CHECK(byId("L4-right")["holes"][3] == nlohmann::json::parse("[0, -6]"));
}
