// Bad plates in a user's catalog: every kind of bad layout, name and format
// refused with a message naming the file, the plate and the problem, and a
// layout made in code checked the same way.
#include <doctest/doctest.h>

#include <cmath>
#include <filesystem>

#include <nlohmann/json.hpp>

#include "planning/catalog/catalog.h"
#include "planning/catalog/detail/catalog_layout.h"
#include "planning/catalog_files.h"

using namespace platefit;

namespace {

// A format-2 catalog of one plate: its names and its layout (or pitches), and the built-in dimensions.
std::string oneShapedPlate(const std::string& layout,
                           const std::string& names = R"("id": "S-1", "article": null, "group": "T/Y/X")",
                           const std::string& version = "2")
{
    return R"({"format_version": )" + version + R"(, "plates": [{)" + names +
           R"(, "description": "test plate", )" + layout + ", " + std::string(test::kRingDimensions) + "}]}";
}

} // namespace

TEST_CASE("bad layouts are refused with a message naming the file, the plate and the problem")
{
    const struct {
        const char* file;
        std::string text;
        const char* problem;
    } cases[] = {
        {"loop.json",
         oneShapedPlate(R"("holes": [[0, 0], [6, 0], [3, 5.2]], "bars": [[0, 1], [1, 2], [2, 0]])"),
         "has a loop: bars[2] (hole 2 to hole 0)"},
        {"apart.json", oneShapedPlate(R"("holes": [[0, 0], [6, 0], [20, 0]], "bars": [[0, 1]])"),
         "is not connected: no bars lead from hole 0 to hole 2"},
        {"index.json", oneShapedPlate(R"("holes": [[0, 0], [6, 0]], "bars": [[0, 5]])"),
         "bars[0] joins vertex 5, but the layout has 2"},
        {"negative_index.json", oneShapedPlate(R"("holes": [[0, 0], [6, 0]], "bars": [[-1, 0]])"),
         "bars[0] joins vertex -1"},
        {"self.json", oneShapedPlate(R"("holes": [[0, 0], [6, 0]], "bars": [[1, 1]])"),
         "bars[0] joins hole 1 to itself"},
        {"twice_bar.json", oneShapedPlate(R"("holes": [[0, 0], [6, 0]], "bars": [[0, 1], [1, 0]])"),
         "bars[1] (hole 1 to hole 0) is a second bar between them (bars[0])"},
        {"short.json", oneShapedPlate(R"("holes": [[0, 0], [5.2, 0]], "bars": [[0, 1]])"),
         "bars[0] (hole 0 to hole 1) is 5.2 mm long; a bar needs at least 5.5 mm"},
        {"crowded.json", oneShapedPlate(R"("holes": [[0, 0], [6, 0], [6, 4]], "bars": [[0, 1], [0, 2]])"),
         "at hole 0, bars[0] and bars[1] are 33.7 degrees apart; their tabs need at least 50.9 degrees"},
        {"close_rings.json",
         oneShapedPlate(R"("holes": [[0, 0], [6, 0], [0, 6], [3, 5.4]], "bars": [[0, 1], [0, 2], [1, 3]])"),
         "hole 2 and hole 3 are 3.059 mm apart; rings not joined by a bar need at least 5.5 mm"},
        {"crossing.json", oneShapedPlate(R"("holes": [[-10, 0], [10, 0], [0, -10], [0, 10], [10, 10]],
             "bars": [[0, 1], [1, 4], [4, 3], [3, 2]])"),
         "bars[0] and bars[3] pass 0 mm apart"},
        {"huge.json", oneShapedPlate(R"("holes": [[0, 0], [1e9, 0]], "bars": [[0, 1]])"),
         "holes[1][0] must be between -100 and 100 mm, not 1e+09"},
        {"nan.json", oneShapedPlate(R"("holes": [[0, 0], [NaN, 0]], "bars": [[0, 1]])"), "not valid JSON"},
        {"null_coordinate.json", oneShapedPlate(R"("holes": [[0, 0], [null, 0]], "bars": [[0, 1]])"),
         "holes[1] must be [x, y], two numbers in mm"},
        {"one_hole.json", oneShapedPlate(R"("holes": [[0, 0]], "bars": [])"),
         "the layout has 1 holes; a shaped plate has 2 to 32"},
        {"many_holes.json",
         oneShapedPlate(R"("holes": [)" +
                        [] {
                            std::string holes = "[0, 0]";
                            for (int i = 1; i < 33; ++i) {
                                holes += ", [" + std::to_string(6 * i - 96) + ", 0]";
                            }
                            return holes;
                        }() +
                        R"(], "bars": [[0, 1]])"),
         "field 'holes' has 33 points; a plate has at most 32"},
        {"lonely_node.json",
         oneShapedPlate(R"("holes": [[0, 0], [6, 0]], "nodes": [[12, 0]], "bars": [[0, 1], [1, 2]])"),
         "node 0 joins only 1 bar; a node (a junction without a hole) joins at least 2"},
        {"no_bars.json", oneShapedPlate(R"("holes": [[0, 0], [6, 0]])"), "field 'bars' must be a list"},
        {"float_bar.json", oneShapedPlate(R"("holes": [[0, 0], [6, 0]], "bars": [[0, 1.5]])"),
         "bars[0] must be [i, j], two vertex indices"},
        {"no_article.json",
         oneShapedPlate(R"("holes": [[0, 0], [6, 0]], "bars": [[0, 1]])", R"("id": "S-1")"),
         "plate 1: missing field 'article'"},
        {"null_article_no_id.json",
         oneShapedPlate(R"("holes": [[0, 0], [6, 0]], "bars": [[0, 1]])", R"("article": null, "group": "L")"),
         "a plate whose article is null needs an 'id'"},
        {"empty_article.json",
         oneShapedPlate(R"("holes": [[0, 0], [6, 0]], "bars": [[0, 1]])",
                        R"("id": "S", "article": "", "group": "L")"),
         "field 'article' must be a non-empty string or null"},
        {"bad_id.json",
         oneShapedPlate(R"("holes": [[0, 0], [6, 0]], "bars": [[0, 1]])",
                        R"("id": "../up", "article": null, "group": "L")"),
         "the id '../up' must be letters, digits"},
        {"no_group.json",
         oneShapedPlate(R"("holes": [[0, 0], [6, 0]], "bars": [[0, 1]])", R"("id": "S", "article": null)"),
         "('S'): a shaped plate (holes, bars) needs a 'group'"},
        {"odd_group.json",
         oneShapedPlate(R"("holes": [[0, 0], [6, 0]], "bars": [[0, 1]])",
                        R"("id": "S", "article": null, "group": "Z")"),
         "field 'group' must be \"straight\", \"L\", \"T/Y/X\" or \"curved\""},
        {"straight_group.json",
         oneShapedPlate(R"("holes": [[0, 0], [6, 0]], "bars": [[0, 1]])",
                        R"("id": "S", "article": null, "group": "straight")"),
         "a shaped plate (holes, bars) is not in group \"straight\""},
        {"curved_pitches.json",
         oneShapedPlate(R"("pitches": [6])", R"("id": "S", "article": null, "group": "curved")"),
         "a plate with 'pitches' is in group \"straight\", not \"curved\""},
        {"both.json", oneShapedPlate(R"("pitches": [6], "holes": [[0, 0], [6, 0]], "bars": [[0, 1]])"),
         "has 'pitches' and a layout"},
        {"neither.json", oneShapedPlate(R"("units": "mm")"),
         "needs 'pitches' (a straight plate) or 'holes' and 'bars' (a shaped plate)"},
        {"nodes_v1.json", oneShapedPlate(R"("nodes": [])", R"("id": "S", "article": "A")", "1"),
         "a layout (holes, nodes, bars) needs format_version 2"},
        {"version_1_layout.json",
         oneShapedPlate(R"("holes": [[0, 0], [6, 0]], "bars": [[0, 1]])", R"("article": "S", "group": "L")",
                        "1"),
         "a layout (holes, nodes, bars) needs format_version 2"},
        {"version_1_null.json", oneShapedPlate(R"("pitches": [6])", R"("id": "S", "article": null)", "1"),
         "field 'article' must be a non-empty string"},
        {"version_3.json", oneShapedPlate(R"("pitches": [6])", R"("article": "S")", "3"),
         "format_version 3 is not supported (this platefit reads 1 to 2)"},
        {"version_0.json", oneShapedPlate(R"("pitches": [6])", R"("article": "S")", "0"),
         "format_version 0 is not supported"},
    };
    for (const auto& c : cases) {
        const std::string error = test::checkRefused(c.file, c.text, c.problem);
        if (std::string(c.file) != "nan.json" && std::string(c.file).rfind("version_", 0) != 0) {
            CHECK_MESSAGE(error.find("plate 1") != std::string::npos, error);
        }
    }
}

TEST_CASE("ids and articles each name one plate")
{
    const std::string layout =
        R"("holes": [[0, 0], [6, 0]], "bars": [[0, 1]], )" + std::string(test::kRingDimensions);
    const auto twoPlates = [&](const std::string& first, const std::string& second) {
        return R"({"format_version": 2, "plates": [{)" + first + R"(, "group": "L", "description": "a", )" +
               layout + "}, {" + second + R"(, "group": "L", "description": "b", )" + layout + "}]}";
    };
    const struct {
        const char* file;
        std::string text;
        const char* problem;
    } cases[] = {
        {"same_id.json", twoPlates(R"("id": "A", "article": null)", R"("id": "A", "article": null)"),
         "id 'A' is listed twice (plate 1 and plate 2)"},
        {"same_article.json", twoPlates(R"("id": "A", "article": "N-1")", R"("id": "B", "article": "N-1")"),
         "article 'N-1' is listed twice (plate 1 and plate 2)"},
        {"id_is_article.json", twoPlates(R"("id": "A", "article": "B")", R"("id": "B", "article": null)"),
         "'B' is one plate's id and another's article"},
    };
    for (const auto& c : cases) {
        test::checkRefused(c.file, c.text, c.problem);
    }
    // Two plates without articles are no clash.
    CHECK(
        Catalog::fromFile(test::writeCatalogFile("two_null.json", twoPlates(R"("id": "A", "article": null)",
                                                                            R"("id": "B", "article": null)")))
            .ok());
}

TEST_CASE("a layout made in code is checked the same way, a NaN among its coordinates too")
{
    PlateLayout layout{{{0.0f, 0.0f}, {6.0f, 0.0f}}, {}, {{0, 1}}};
    CHECK(checkLayout(layout, 5.0f, 2.0f).ok());
    layout.holes[1].y = std::nanf("");
    const Status nan = checkLayout(layout, 5.0f, 2.0f);
    REQUIRE_FALSE(nan.ok());
    CHECK_MESSAGE(nan.error().find("holes[1][1] must be between -100 and 100 mm, not nan") !=
                      std::string::npos,
                  nan.error());
    // Through the parser, a NaN the JSON library holds (it writes NaN as null).
    nlohmann::json plate = {{"holes", {{0.0, 0.0}, {std::nan(""), 0.0}}}, {"bars", {{0, 1}}}};
    const Expected<PlateLayout> parsed =
        parseLayout(plate, 5.0f, 2.0f, "plate catalog 'code': plate 1 ('S')");
    REQUIRE_FALSE(parsed.ok());
    CHECK_MESSAGE(
        parsed.error().find("plate 1 ('S'): holes[1][0] must be between -100 and 100 mm, not nan") !=
            std::string::npos,
        parsed.error());
}
