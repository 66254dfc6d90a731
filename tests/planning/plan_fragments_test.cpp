// A plan's moved fragments in the file: fragments[{select {piece, triangles},
// transform, rmse_mm when aligned to the mirror}], saved and read back equal to the bit; every bad field refused
// with a message naming it; a plan without them reads with none.
#include <doctest/doctest.h>

#include <fstream>
#include <string>
#include <utility>

#include <nlohmann/json.hpp>

#include "planning/plan/plan.h"
#include "support/test_files.h"

using namespace platefit;

namespace {

bool has(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

const std::string kIdentity = "[[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]";

std::string planWithFragments(const std::string& fragments)
{
    return R"({"version": 3, "mesh": {"path": "bone.stl"}, "plates": [], "fragments": )" + fragments + "}";
}

Expected<Plan> loadText(const std::string& text)
{
    const auto path = test::scratchDir("plan_fragments/case") / "plan.json";
    test::writeBytes(path, text);
    return loadPlan(path);
}

} // namespace

TEST_CASE("moved fragments survive saving and loading exactly")
{
    Plan plan;
    plan.meshPath = "bone.stl";
    // One aligned to the mirror (its RMS kept), one moved by hand.
    plan.fragments = {{2, 5120, motionFromAngles({3.25, -7.5, 11.0}, {0.1, -4.0, 2.7}, {40.0, -60.0, 5.0}), 0.4375},
                      {5, 12, {glm::dmat3(1.0), glm::dvec3(1.0 / 3.0, 0.0, 0.0)}}};
    const auto path = test::scratchDir("plan_fragments/round_trip") / "plan.json";
    REQUIRE(savePlan(plan, path));
    const auto loaded = loadPlan(path);
    REQUIRE_MESSAGE(loaded.ok(), loaded.error());
    CHECK(loaded->fragments == plan.fragments);

    const auto none = loadText(R"({"version": 2, "mesh": {"path": "bone.stl"}, "plates": []})");
    REQUIRE(none);
    CHECK(none->fragments.empty());
}

TEST_CASE("bad fragments in a plan are refused with the field named")
{
    const std::vector<std::pair<std::string, std::string>> cases{
        {R"({"select": {"piece": 2, "triangles": 10}})", "fragments[0].transform is missing"},
        {R"({"transform": )" + kIdentity + "}", "fragments[0].select is missing"},
        {R"({"select": {"triangles": 10}, "transform": )" + kIdentity + "}",
         "fragments[0].select.piece is missing"},
        {R"({"select": {"piece": 0, "triangles": 10}, "transform": )" + kIdentity + "}",
         "fragments[0].select.piece must be between 1 and"},
        {R"({"select": {"piece": 1.5, "triangles": 10}, "transform": )" + kIdentity + "}",
         "fragments[0].select.piece must be a whole number"},
        {R"({"select": {"piece": 2, "triangles": -3}, "transform": )" + kIdentity + "}",
         "fragments[0].select.triangles must be between 1 and"},
        {R"({"select": {"piece": 2, "triangles": 10}, "transform": [[1, 0, 0, 0]]})",
         "fragments[0].transform must be 4 rows of 4 numbers"},
        {R"({"select": {"piece": 2, "triangles": 10}, "transform": [[1, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]})",
         "fragments[0].transform[0] must be a row of 4 numbers"},
        {R"({"select": {"piece": 2, "triangles": 10}, "transform": [[1, 0, 0, "x"], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]})",
         "fragments[0].transform[0][3] must be a number"},
        {R"({"select": {"piece": 2, "triangles": 10}, "transform": [[2, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]})",
         "is not a rigid motion: its 3x3 part is not a rotation"},
        {R"({"select": {"piece": 2, "triangles": 10}, "transform": [[-1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]})",
         "a mirror image, not a rotation"},
        {R"({"select": {"piece": 2, "triangles": 10}, "transform": [[1, 0, 0, 1e9], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]})",
         "its translation must be between"},
        {R"({"select": {"piece": 2, "triangles": 10}, "transform": [[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 1, 1]]})",
         "the last row is not 0 0 0 1"},
        {"7", "fragments[0] must be an object"},
        {R"({"select": {"piece": 2, "triangles": 10}, "transform": )" + kIdentity + R"(, "rmse_mm": "small"})",
         "fragments[0].rmse_mm must be a number"},
        {R"({"select": {"piece": 2, "triangles": 10}, "transform": )" + kIdentity + R"(, "rmse_mm": -0.5})",
         "fragments[0].rmse_mm must be between 0 and 1000"},
    };
    for (const auto& [fragment, message] : cases) {
        const auto plan = loadText(planWithFragments("[" + fragment + "]"));
        REQUIRE_FALSE(plan.ok());
        CAPTURE(plan.error());
        CHECK(has(plan.error(), message));
        CHECK(has(plan.error(), "plan.json"));
    }
    const std::string twice = R"({"select": {"piece": 2, "triangles": 10}, "transform": )" + kIdentity + "}";
    const auto duplicated = loadText(planWithFragments("[" + twice + ", " + twice + "]"));
    REQUIRE_FALSE(duplicated.ok());
    CHECK(has(duplicated.error(), "fragments[1] moves piece 2 again"));
    const auto notAList = loadText(planWithFragments("{}"));
    REQUIRE_FALSE(notAList.ok());
    CHECK(has(notAList.error(), "fragments"));
}

TEST_CASE("a fracture line that splits the bone says so in the plan, and only then")
{
    Plan plan;
    plan.meshPath = "bone.stl";
    plan.fractures = {{{{0.0f, -4.0f, 6.0f}, {0.0f, 4.0f, 6.0f}}, true}, {{{5.0f, 0.0f, 6.0f}}, false}};
    const auto path = test::scratchDir("plan_fragments/splits") / "plan.json";
    REQUIRE(savePlan(plan, path));
    std::ifstream file(path);
    const nlohmann::json written = nlohmann::json::parse(file);
    CHECK(written["fractures"][0]["splits_bone"] == true);
    CHECK_FALSE(written["fractures"][1].contains("splits_bone"));
    const auto loaded = loadPlan(path);
    REQUIRE_MESSAGE(loaded.ok(), loaded.error());
    CHECK(loaded->fractures == plan.fractures);

    const auto notFlag = loadText(
        R"({"version": 3, "mesh": {"path": "bone.stl"}, "plates": [], "fractures": [{"points": [[0, 0, 0]], "splits_bone": "yes"}]})");
    REQUIRE_FALSE(notFlag);
    CHECK(has(notFlag.error(), "fractures[0].splits_bone"));
}
