// Hostile plan files (issue 11, defects 1, 2, 3, 10, 11): numbers no double
// holds, nesting 100 000 deep, numbers outside their documented ranges,
// integers past int, and a bone path that is not UTF-8. Each gives a message
// naming the file and the field; none throws or crashes.
#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "core/limits.h"
#include "planning/plan/plan.h"
#include "support/test_files.h"

using namespace platefit;

namespace {

// A plan whose one plate has `field` set to `value` (text as in the file).
std::string planWithPlateField(const std::string& field, const std::string& value)
{
    std::string plate =
        R"({"article": "M-4322", "center": [0, 0, 50], "direction": [1, 0, 0], "accuracy": 1)";
    plate += ", \"" + field + "\": " + value + "}";
    // A later key of the same name wins in the library's reading: put the field last.
    return R"({"version": 1, "mesh": {"path": "bone.stl"}, "plates": [)" + plate + "]}";
}

std::string planWithMesh(const std::string& meshFields, const std::string& version = "1")
{
    return R"({"version": )" + version + R"(, "mesh": {"path": "bone.stl")" + meshFields +
           R"(}, "plates": []})";
}

// The message of loading text as a plan; the load must fail and name the file.
std::string errorOf(const std::string& text)
{
    const auto path = test::scratchDir("plan_hostile/case") / "plan.json";
    std::ofstream(path, std::ios::binary) << text;
    const auto plan = loadPlan(path);
    REQUIRE_FALSE(plan.ok());
    CHECK(plan.error().find(path.string()) != std::string::npos);
    return plan.error();
}

bool has(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

} // namespace

TEST_CASE("defect 1: a number no double holds is a message in any field, not an exception")
{
    for (const std::string& text :
         {planWithPlateField("accuracy", "1e400"), planWithPlateField("center", "[1e400, 0, 0]"),
          planWithPlateField("direction", "[0, -1e400, 0]"), planWithMesh(", \"scale\": 1e400"),
          planWithMesh(", \"iso\": -1e400"), planWithMesh("", "1e400")}) {
        INFO(text);
        CHECK(has(errorOf(text), "out of range"));
    }
    // Past float but within double: refused by the field, not turned into infinity.
    CHECK(has(errorOf(planWithPlateField("accuracy", "1e300")), "plates[0].accuracy must be a number"));
}

TEST_CASE("defect 2: nesting 100 000 deep is refused before parsing, and messages never dump a value")
{
    const std::string deep = std::string(100000, '[') + std::string(100000, ']');
    const std::string centre = errorOf(planWithPlateField("center", deep));
    CHECK(has(centre, "nest deeper than 64 levels"));
    CHECK(centre.size() < 300);
    CHECK(has(errorOf(planWithMesh("", deep)), "nest deeper than 64 levels"));
    // Within the depth limit, a wrong container is described in a few words.
    const std::string nested = std::string(30, '[') + std::string(30, ']');
    const std::string version = errorOf(planWithMesh("", nested));
    CHECK(has(version, "version must be an integer"));
    CHECK(has(version, "an array of 1 items"));
    CHECK(version.find("[[") == std::string::npos);
    const std::string longText(5000, 'x');
    const std::string article = errorOf(planWithPlateField("article", "[\"" + longText + "\"]"));
    CHECK(article.size() < 300);
}

TEST_CASE("defect 3: plan numbers outside their documented ranges are refused, the bounds read")
{
    const struct {
        std::string text;
        const char* says;
    } cases[] = {
        {planWithPlateField("accuracy", "1e-9"),
         "plates[0].accuracy must be between 0.1 and 5 mm, not 1e-09"},
        {planWithPlateField("accuracy", "5.5"), "plates[0].accuracy must be between 0.1 and 5 mm"},
        {planWithPlateField("accuracy", "0"), "plates[0].accuracy must be between 0.1 and 5 mm"},
        {planWithPlateField("center", "[0, 10000.5, 0]"),
         "plates[0].center[1] must be between -10000 and 10000 mm"},
        {planWithPlateField("direction", "[0, 0, 0]"), "plates[0].direction must not be zero"},
        {planWithPlateField("markers", R"([{"s": 1, "position": [0, 0, 2e4]}])"),
         "plates[0].markers[0].position[2] must be between -10000 and 10000 mm"},
        {planWithPlateField("markers", R"([{"s": 1e5, "position": [0, 0, 0]}])"),
         "plates[0].markers[0].s must be between"},
        {planWithMesh(", \"step\": 9"), "mesh.step must be between 1 and 8, not 9"},
        {planWithMesh(", \"step\": 0"), "mesh.step must be between 1 and 8"},
        {planWithMesh(", \"scale\": 1e-4"), "mesh.scale must be between 0.001 and 1000"},
        {planWithMesh(", \"scale\": 2000"), "mesh.scale must be between 0.001 and 1000"},
        {planWithMesh(", \"iso\": 2e9"), "mesh.iso must be between"},
    };
    for (const auto& bad : cases) {
        INFO(bad.text);
        CHECK(has(errorOf(bad.text), bad.says));
    }
    // The bounds themselves are inside.
    const auto path = test::scratchDir("plan_hostile/bounds") / "plan.json";
    std::ofstream(path)
        << R"({"version": 1, "mesh": {"path": "bone.nrrd", "scale": 0.001, "step": 8, "iso": 300},
        "plates": [{"article": "M-4322", "center": [-10000, 0, 10000], "direction": [0, 0, 1], "accuracy": 0.1},
                   {"article": "M-4138", "center": [0, 0, 0], "direction": [1, 0, 0], "accuracy": 5}]})";
    const auto plan = loadPlan(path);
    REQUIRE(plan.ok());
    CHECK(plan->meshStep == 8);
    CHECK(plan->plates[0].accuracy == doctest::Approx(0.1));
    CHECK(plan->plates[1].accuracy == 5.0f);
}

TEST_CASE("defect 10: integers past int are refused, never wrapped")
{
    // 4294967297 is 2^32 + 1: wrapped to 32 bits it reads as version 1.
    CHECK(has(errorOf(planWithMesh("", "4294967297")),
              "version must be an integer from -2147483648 to 2147483647, not 4294967297"));
    CHECK(has(errorOf(planWithMesh("", "-4294967295")), "not -4294967295"));
    CHECK(has(errorOf(planWithMesh("", "18446744073709551615")), "not 18446744073709551615"));
    CHECK(has(errorOf(planWithMesh(", \"step\": 4294967297")), "mesh.step must be an integer"));
}

TEST_CASE("defect 11: a bone path that is not UTF-8 is refused when saving, with a message and no file")
{
    const auto folder = test::scratchDir("plan_hostile/utf8");
    Plan plan;
    plan.meshPath = folder / "sch\xe4"
                             "del.stl"; // Latin-1 "ä": not UTF-8
    plan.plates.push_back({"M-4322", {0, 0, 50}, {1, 0, 0}, {}, BaselineMethod::Walk, 1.0f, true});
    const auto path = folder / "plan.json";
    Status saved = Done{};
    CHECK_NOTHROW(saved = savePlan(plan, path));
    REQUIRE_FALSE(saved.ok());
    CHECK(has(saved.error(), "is not valid UTF-8"));
    CHECK(has(saved.error(), path.string()));
    CHECK(std::filesystem::is_empty(folder)); // neither the plan nor a temporary file
    // A valid UTF-8 name (the same letter, encoded) saves and reads back.
    plan.meshPath = folder / "sch\xc3\xa4"
                             "del.stl";
    REQUIRE(savePlan(plan, path).ok());
    const auto loaded = loadPlan(path);
    REQUIRE(loaded.ok());
    CHECK(loaded->meshPath == plan.meshPath);
}
