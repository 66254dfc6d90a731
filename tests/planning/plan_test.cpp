// Plans on disk: hashes against known FNV-1a values, round trips, where the
// surface's path is written, and a clear message for each kind of bad file.
#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "planning/bone/detail/bone_hash.h"
#include "planning/plan/plan.h"

using namespace platefit;

namespace {

std::filesystem::path freshFolder(const std::string& name)
{
    const auto folder = std::filesystem::path(PLATEFIT_TEST_OUTPUT_DIR) / "plan_test" / name;
    std::filesystem::remove_all(folder);
    std::filesystem::create_directories(folder);
    return folder;
}

void writeText(const std::filesystem::path& path, const std::string& text)
{
    std::ofstream(path, std::ios::binary) << text;
}

std::string readText(const std::filesystem::path& path)
{
    std::stringstream text;
    text << std::ifstream(path, std::ios::binary).rdbuf();
    return text.str();
}

Plan samplePlan(const std::filesystem::path& meshPath)
{
    Plan plan;
    plan.meshPath = meshPath;
    plan.meshHash = "0123456789abcdef";
    plan.meshScale = 0.5f;
    plan.meshIso = 2.9f;
    plan.meshStep = 2;
    plan.meshAllPieces = true;
    plan.meshSpace = SurfaceSpace::Ras;
    PlannedPlate first{"M-4322", {1.5f, -2.25f, 3.0f}, {0.0f, 1.0f, 0.0f}, {}, BaselineMethod::Walk, 1.0f,
                       true};
    first.markers = {{-6.0f, {1.0f, 2.0f, 3.0f}}, {12.5f, {-4.0f, 5.0f, 6.125f}}};
    first.shift = -4.7f; // slid along its path onto a gap
    const PlannedPlate second{"M-4138", {10, 20, 30}, {0.6f, 0.8f, 0.0f}, {}, BaselineMethod::Cascade,
                              0.5f,     false};
    plan.plates = {first, second};
    return plan;
}

// A valid plan file with one part replaced, for the bad-file cases.
std::string planText(const std::string& version, const std::string& plate)
{
    return R"({"version": )" + version + R"(, "mesh": {"path": "bone.stl"}, "plates": [)" + plate + "]}";
}

const std::string goodPlate = R"({"article": "M-4322", "center": [0, 0, 50], "direction": [1, 0, 0]})";

// A version-2 plan with these fracture lines and one plate with these extra fields.
std::string fracturePlan(const std::string& fractures, const std::string& plateFields)
{
    return R"({"version": 2, "mesh": {"path": "bone.stl"}, "plates": [{"article": "M-4322", )"
           R"("center": [0, 0, 50], "direction": [1, 0, 0])" +
           plateFields + R"(}], "fractures": )" + fractures + "}";
}

std::string loadError(const std::string& name, const std::string& text)
{
    const auto path = freshFolder("bad") / name;
    writeText(path, text);
    const auto plan = loadPlan(path);
    REQUIRE_FALSE(plan.ok());
    CHECK(plan.error().find(path.string()) != std::string::npos);
    return plan.error();
}

} // namespace

TEST_CASE("hashFile is FNV-1a 64 of the bytes, as 16 hex digits")
{
    const auto folder = freshFolder("hash");
    writeText(folder / "a.txt", "a");
    writeText(folder / "foobar.txt", "foobar");
    writeText(folder / "empty.txt", "");
    CHECK(hashFile(folder / "a.txt").value() == "af63dc4c8601ec8c");
    CHECK(hashFile(folder / "foobar.txt").value() == "85944171f73967e8");
    CHECK(hashFile(folder / "empty.txt").value() == "cbf29ce484222325");
    const auto missing = hashFile(folder / "missing.stl");
    REQUIRE_FALSE(missing.ok());
    CHECK(missing.error().find("missing.stl") != std::string::npos);
}

TEST_CASE("a plan survives saving and loading, with the surface beside it written relative")
{
    const auto folder = freshFolder("round_trip");
    const Plan plan = samplePlan(folder / "bone.stl");
    const auto path = folder / "plan.json";
    REQUIRE(savePlan(plan, path).ok());
    CHECK_FALSE(std::filesystem::exists(path.string() + ".partial"));
    CHECK(readText(path).find(R"("path": "bone.stl")") != std::string::npos);

    const auto loaded = loadPlan(path);
    REQUIRE(loaded.ok());
    CHECK(loaded->meshPath == std::filesystem::absolute(folder / "bone.stl").lexically_normal());
    CHECK(loaded->meshHash == plan.meshHash);
    CHECK(loaded->meshScale == plan.meshScale);
    CHECK(loaded->meshIso == plan.meshIso);
    CHECK(readText(path).find(R"("step": 2)") != std::string::npos);
    CHECK(readText(path).find(R"("all_pieces": true)") != std::string::npos);
    CHECK(loaded->meshStep == 2);
    CHECK(loaded->meshAllPieces);
    CHECK(loaded->meshSpace == SurfaceSpace::Ras);
    CHECK(readText(path).find(R"("space": "RAS")") != std::string::npos);
    // The slid plate's shift as typed; the other plate has none to write.
    CHECK(readText(path).find(R"("shift_mm": -4.7)") != std::string::npos);
    CHECK(readText(path).find("shift_mm") == readText(path).rfind("shift_mm"));
    // shift_mm is optional: it needs no format of its own (3 is the plates' ids and offsets).
    CHECK(readText(path).find(R"("version": 3)") != std::string::npos);
    // A plate is written by its catalog name under "plate"; no offset to write for either.
    CHECK(readText(path).find(R"("plate": "M-4322")") != std::string::npos);
    CHECK(readText(path).find("\"article\"") == std::string::npos);
    CHECK(readText(path).find("offset_mm") == std::string::npos);
    REQUIRE(loaded->plates.size() == 2);
    for (std::size_t i = 0; i < 2; ++i) {
        const PlannedPlate& a = plan.plates[i];
        const PlannedPlate& b = loaded->plates[i];
        CHECK(a.id == b.id);
        CHECK(a.centre == b.centre);
        CHECK(a.direction == b.direction);
        CHECK(a.method == b.method);
        CHECK(a.accuracy == b.accuracy);
        CHECK(a.kept == b.kept);
        CHECK(a.shift == b.shift);
        REQUIRE(a.markers.size() == b.markers.size());
        for (std::size_t m = 0; m < a.markers.size(); ++m) {
            CHECK(a.markers[m].s == b.markers[m].s);
            CHECK(a.markers[m].position == b.markers[m].position);
        }
    }

    // Saving over an existing plan replaces it.
    Plan smaller = plan;
    smaller.plates.pop_back();
    REQUIRE(savePlan(smaller, path).ok());
    CHECK(loadPlan(path)->plates.size() == 1);
}

TEST_CASE("a plan records the surface source it was placed on and gives it back")
{
    const auto folder = freshFolder("source");
    writeText(folder / "bone.stl", "foobar");
    const SurfaceSource placedOn{folder / "bone.stl", 0.5f, boneHu, 3, true};
    Plan plan;
    recordSurfaceSource(plan, placedOn, hashBoneSource(placedOn.path).value());
    CHECK(plan.meshHash == "85944171f73967e8"); // FNV-1a 64 of "foobar"
    CHECK(plan.meshStep == 3);
    CHECK(plan.meshAllPieces);
    CHECK(surfaceSourceOf(plan) == placedOn);
    REQUIRE(savePlan(plan, folder / "plan.json").ok());
    const auto loaded = loadPlan(folder / "plan.json");
    REQUIRE(loaded.ok());
    CHECK(surfaceSourceOf(*loaded) == placedOn);

    recordSurfaceSource(plan, {folder / "missing.stl", 1.0f, std::nullopt, 1, false}, "");
    CHECK(plan.meshHash.empty()); // unknown, not a reason to refuse saving
    CHECK(plan.meshStep == 1);
    CHECK_FALSE(plan.meshAllPieces);
}

TEST_CASE("the surface's path: relative below the plan's folder, absolute elsewhere")
{
    const auto folder = freshFolder("paths");
    std::filesystem::create_directories(folder / "plans");
    const auto below = folder / "plans" / "plan_below.json";
    REQUIRE(savePlan(samplePlan(folder / "plans" / "meshes" / "bone.stl"), below).ok());
    CHECK(readText(below).find(R"("path": "meshes/bone.stl")") != std::string::npos);
    CHECK(loadPlan(below)->meshPath == std::filesystem::absolute(folder / "plans" / "meshes" / "bone.stl"));

    const auto beside = folder / "plans" / "plan_outside.json";
    const auto outside = std::filesystem::absolute(folder / "elsewhere" / "bone.stl");
    REQUIRE(savePlan(samplePlan(outside), beside).ok());
    CHECK(readText(beside).find("\"path\": \"" + outside.generic_string() + "\"") != std::string::npos);
    CHECK(loadPlan(beside)->meshPath == outside);

    // A plan moved together with its surface still finds it.
    std::filesystem::rename(folder / "plans", folder / "moved");
    CHECK(loadPlan(folder / "moved" / "plan_below.json")->meshPath ==
          std::filesystem::absolute(folder / "moved" / "meshes" / "bone.stl"));
}

TEST_CASE("optional fields take their defaults")
{
    const auto path = freshFolder("defaults") / "plan.json";
    writeText(path, planText("1", goodPlate));
    const auto plan = loadPlan(path);
    REQUIRE(plan.ok());
    CHECK(plan->meshHash.empty());
    CHECK(plan->meshScale == 1.0f);
    CHECK_FALSE(plan->meshIso.has_value());
    // A plan from before step and all_pieces were stored: full resolution, largest piece.
    CHECK(plan->meshStep == 1);
    CHECK_FALSE(plan->meshAllPieces);
    CHECK(plan->meshSpace == SurfaceSpace::Lps); // every plan before the frame was recorded was LPS
    REQUIRE(plan->plates.size() == 1);
    CHECK(plan->plates[0].method == BaselineMethod::Walk);
    CHECK(plan->plates[0].accuracy == 1.0f);
    CHECK_FALSE(plan->plates[0].kept);
    CHECK(plan->plates[0].markers.empty());
    CHECK(plan->plates[0].shift == 0.0f); // a plan from before plates were slid onto gaps
}

TEST_CASE("fracture lines and the line each plate crosses survive saving and loading")
{
    const auto folder = freshFolder("fractures");
    Plan plan = samplePlan(folder / "bone.stl");
    plan.fractures = {{{{0.5f, -20.25f, 3.0f}, {1.0f, 0.0f, 3.125f}, {2.0f, 20.0f, 2.75f}}},
                      {{{-7.0f, 1.0f, 0.0f}}}};
    plan.plates[0].across = 1;
    const auto path = folder / "plan.json";
    REQUIRE(savePlan(plan, path).ok());
    const nlohmann::json written = nlohmann::json::parse(readText(path));
    CHECK(written["version"] == 3);
    CHECK(written["fractures"][0]["points"][1] == nlohmann::json::array({1.0, 0.0, 3.125}));
    CHECK(written["plates"][0]["across"] == 1);
    CHECK_FALSE(written["plates"][1].contains("across")); // a plate across no line has no field

    const auto loaded = loadPlan(path);
    REQUIRE_MESSAGE(loaded.ok(), (loaded.ok() ? "" : loaded.error()));
    REQUIRE(loaded->fractures.size() == 2);
    for (std::size_t i = 0; i < 2; ++i) {
        CHECK(loaded->fractures[i].points == plan.fractures[i].points);
    }
    CHECK(loaded->plates[0].across == std::optional<int>(1));
    CHECK_FALSE(loaded->plates[1].across);

    // A plan with no lines still says so: an empty list.
    plan.fractures.clear();
    plan.plates[0].across.reset();
    REQUIRE(savePlan(plan, path).ok());
    CHECK(nlohmann::json::parse(readText(path))["fractures"] == nlohmann::json::array());
    CHECK(loadPlan(path)->fractures.empty());
}

TEST_CASE("a version-1 plan, written before fracture lines, reads with none")
{
    const auto path = freshFolder("version_1") / "plan.json";
    // As platefit wrote them before version 2: no fractures, no across.
    writeText(path, R"({"format": "platefit-plan", "version": 1,
        "mesh": {"path": "bone.stl", "hash": "0123456789abcdef", "scale": 1.0, "step": 1,
                 "all_pieces": false, "space": "LPS"},
        "plates": [{"article": "M-4322", "center": [1.5, -2.25, 3.0], "direction": [0.0, 1.0, 0.0],
                    "markers": [{"s": -6.0, "position": [1.0, 2.0, 3.0]}], "method": "walk",
                    "accuracy": 1.0, "kept": true},
                   {"article": "M-4138", "center": [10, 20, 30], "direction": [0.6, 0.8, 0.0],
                    "markers": [], "method": "cascade", "accuracy": 0.5, "kept": false}]})");
    const auto plan = loadPlan(path);
    REQUIRE_MESSAGE(plan.ok(), (plan.ok() ? "" : plan.error()));
    CHECK(plan->fractures.empty());
    REQUIRE(plan->plates.size() == 2);
    CHECK(plan->plates[0].centre == glm::vec3(1.5f, -2.25f, 3.0f));
    CHECK(plan->plates[0].markers.size() == 1);
    CHECK(plan->plates[1].method == BaselineMethod::Cascade);
    CHECK_FALSE(plan->plates[0].across);
    CHECK_FALSE(plan->plates[1].across);

    // Its "article" names the plate as "plate" does now.
    CHECK(plan->plates[0].id == "M-4322");
    CHECK(plan->plates[1].id == "M-4138");
    CHECK(plan->plates[0].offsetMm == 0.0f);

    // Saved again, it is a version-3 plan with the same plates.
    REQUIRE(savePlan(*plan, path).ok());
    const auto again = loadPlan(path);
    REQUIRE(again.ok());
    CHECK(readText(path).find(R"("version": 3)") != std::string::npos);
    CHECK(again->plates[1].direction == plan->plates[1].direction);
    CHECK(again->plates[1].id == "M-4138");
}

TEST_CASE(
    "a plate's offset and a shaped plate's id survive saving and loading; older plans name it by article")
{
    const auto folder = freshFolder("version_3");
    Plan plan = samplePlan(folder / "bone.stl");
    plan.plates[0].offsetMm = 1.25f;
    plan.plates[1].id = "L4-left";
    const auto path = folder / "plan.json";
    REQUIRE(savePlan(plan, path).ok());
    const nlohmann::json written = nlohmann::json::parse(readText(path));
    CHECK(written["plates"][0]["plate"] == "M-4322");
    CHECK(written["plates"][0]["offset_mm"] == 1.25);
    CHECK(written["plates"][1]["plate"] == "L4-left");
    CHECK_FALSE(written["plates"][1].contains("offset_mm")); // 0 is not written
    CHECK_FALSE(written["plates"][0].contains("article"));
    const auto loaded = loadPlan(path);
    REQUIRE_MESSAGE(loaded.ok(), (loaded.ok() ? "" : loaded.error()));
    CHECK(loaded->plates[0].offsetMm == 1.25f);
    CHECK(loaded->plates[0].id == "M-4322");
    CHECK(loaded->plates[1].offsetMm == 0.0f);
    CHECK(loaded->plates[1].id == "L4-left");

    // An offset as typed: 0.3 is written as 0.3; the range's ends read.
    plan.plates[0].offsetMm = 0.3f;
    plan.plates[1].offsetMm = 2.0f;
    REQUIRE(savePlan(plan, path).ok());
    CHECK(readText(path).find(R"("offset_mm": 0.3)") != std::string::npos);
    CHECK(loadPlan(path)->plates[1].offsetMm == 2.0f);

    // A version-2 plan, as platefit wrote it, names its plates by "article".
    writeText(path, fracturePlan("[]", R"(, "kept": true)"));
    const auto legacy = loadPlan(path);
    REQUIRE_MESSAGE(legacy.ok(), (legacy.ok() ? "" : legacy.error()));
    REQUIRE(legacy->plates.size() == 1);
    CHECK(legacy->plates[0].id == "M-4322");
    CHECK(legacy->plates[0].kept);
    CHECK(legacy->plates[0].offsetMm == 0.0f);
}

TEST_CASE("bad plan files say what is wrong and where")
{
    CHECK(loadError("not_json.json", "{\"version\": 1,").find("not valid JSON") != std::string::npos);
    CHECK(loadError("array.json", "[1, 2]").find("must be a JSON object") != std::string::npos);
    const std::string newer = loadError("newer.json", planText("4", goodPlate));
    CHECK(newer.find("version 4 is newer than this platefit reads (3)") != std::string::npos);
    CHECK(newer.find("update platefit") != std::string::npos);
    std::string manyPoints = "[0, 0, 0]";
    for (int i = 1; i <= 1000; ++i) {
        manyPoints += ", [" + std::to_string(i % 20) + ", 0, 0]";
    }
    // Each bad file and what its message must say (besides naming the file).
    const std::string plate = R"("article": "M-4322", "center": [0, 0, 0], "direction": [1, 0, 0])";
    const struct {
        const char* name;
        std::string text;
        const char* says;
    } cases[] = {
        {"no_version.json", R"({"mesh": {"path": "a.stl"}, "plates": []})", "version is missing"},
        {"text_version.json", planText("\"1\"", goodPlate), "version must be an integer"},
        {"no_mesh_path.json", R"({"version": 1, "mesh": {}, "plates": []})", "mesh.path is missing"},
        {"no_plates.json", R"({"version": 1, "mesh": {"path": "a.stl"}})", "plates is missing"},
        {"plates_object.json", R"({"version": 1, "mesh": {"path": "a.stl"}, "plates": {}})",
         "plates must be an array"},
        {"no_center.json", planText("1", R"({"article": "M-4322", "direction": [1, 0, 0]})"),
         "plates[0].center is missing"},
        {"short_center.json",
         planText("1", goodPlate + R"(, {"article": "M-4138", "center": [1, 2], "direction": [1, 0, 0]})"),
         "plates[1].center must be an array of 3 numbers"},
        {"number_article.json",
         planText("1", R"({"article": 4322, "center": [0, 0, 0], "direction": [1, 0, 0]})"),
         "plates[0].article must be a string"},
        {"number_plate.json",
         planText("3", R"({"plate": 4322, "center": [0, 0, 0], "direction": [1, 0, 0]})"),
         "plates[0].plate must be a string"},
        {"no_plate.json", planText("3", R"({"center": [0, 0, 0], "direction": [1, 0, 0]})"),
         "plates[0].plate is missing"},
        {"big_offset.json", planText("3", "{" + plate + R"(, "offset_mm": 2.5})"),
         "plates[0].offset_mm must be between 0 and 2 mm, not 2.5"},
        {"negative_offset.json", planText("3", "{" + plate + R"(, "offset_mm": -1})"),
         "plates[0].offset_mm must be between 0 and 2 mm, not -1"},
        {"text_offset.json", planText("3", "{" + plate + R"(, "offset_mm": "x"})"),
         "plates[0].offset_mm must be a number, not \"x\""},
        {"bad_method.json", planText("1", "{" + plate + R"(, "method": "fly"})"),
         "plates[0].method must be \"walk\" or \"cascade\""},
        {"bad_kept.json", planText("1", "{" + plate + R"(, "kept": 1})"),
         "plates[0].kept must be true or false"},
        {"bad_marker.json", planText("1", "{" + plate + R"(, "markers": [{"s": 1}]})"),
         "plates[0].markers[0].position is missing"},
        {"text_shift.json", planText("1", "{" + plate + R"(, "shift_mm": "5"})"),
         "plates[0].shift_mm must be a number"},
        {"far_shift.json", planText("1", "{" + plate + R"(, "shift_mm": -150})"),
         "plates[0].shift_mm must be between -100 and 100 mm, not -150"},
        {"huge_shift.json", planText("1", "{" + plate + R"(, "shift_mm": 1e300})"),
         "plates[0].shift_mm must be a number"}, // past float
        {"bad_scale.json", R"({"version": 1, "mesh": {"path": "a.stl", "scale": -1}, "plates": []})",
         "mesh.scale must be between 0.001 and 1000, not -1"},
        {"bad_step.json", R"({"version": 1, "mesh": {"path": "a.nrrd", "step": 0}, "plates": []})",
         "mesh.step must be between 1 and 8, not 0"},
        {"half_step.json", R"({"version": 1, "mesh": {"path": "a.nrrd", "step": 1.5}, "plates": []})",
         "mesh.step must be an integer"},
        {"bad_pieces.json",
         R"({"version": 1, "mesh": {"path": "a.nrrd", "all_pieces": "yes"}, "plates": []})",
         "mesh.all_pieces must be true or false"},
        {"bad_iso.json", R"({"version": 1, "mesh": {"path": "a.nrrd", "iso": "soft"}, "plates": []})",
         "mesh.iso a bone threshold is a number, 'bone' (300 HU) or 'dense-bone' (700 HU), not 'soft'"},
        {"bad_space.json", R"({"version": 1, "mesh": {"path": "a.stl", "space": "RAI"}, "plates": []})",
         "mesh.space must be \"LPS\" or \"RAS\", not \"RAI\""},
        {"bool_iso.json", R"({"version": 1, "mesh": {"path": "a.nrrd", "iso": true}, "plates": []})",
         "mesh.iso must be a number"},
        {"fractures_object.json", fracturePlan("{}", ""), "fractures must be an array"},
        {"no_points.json", fracturePlan(R"([{"line": []}])", ""), "fractures[0].points is missing"},
        {"short_point.json", fracturePlan(R"([{"points": [[0, 0, 0]]}, {"points": [[1, 2]]}])", ""),
         "fractures[1].points[0] must be an array of 3 numbers"},
        {"text_across.json", fracturePlan(R"([{"points": [[0, 0, 0]]}])", R"(, "across": "first")"),
         "plates[0].across must be an integer"},
        {"negative_across.json", fracturePlan(R"([{"points": [[0, 0, 0]]}])", R"(, "across": -1)"),
         "plates[0].across must be a fracture's index (0 or more), not -1"},
        {"across_past.json", fracturePlan(R"([{"points": [[0, 0, 0]]}])", R"(, "across": 1)"),
         "plates[0].across 1 names no fracture (the plan has 1)"},
        {"far_point.json", fracturePlan(R"([{"points": [[0, 0, 0], [0, 0, 1e6]]}])", ""),
         "fractures[0].points[1][2] must be between -10000 and 10000 mm, not 1e+06"},
        {"many_points.json", fracturePlan(R"([{"points": [)" + manyPoints + "]}]", ""),
         "fractures[0].points has 1001 points, more than a line may have (1000)"},
        {"across_none.json", planText("1", "{" + plate + R"(, "across": 0})"),
         "plates[0].across 0 names no fracture (the plan has 0)"},
    };
    for (const auto& bad : cases) {
        INFO(bad.name);
        CHECK(loadError(bad.name, bad.text).find(bad.says) != std::string::npos);
    }

    const auto missing = loadPlan(freshFolder("missing") / "nothing.json");
    REQUIRE_FALSE(missing.ok());
    CHECK(missing.error().find("nothing.json") != std::string::npos);
}

TEST_CASE("a plan that cannot be written says so and leaves no temporary file")
{
    const auto folder = freshFolder("unwritable");
    const auto path = folder / "no_such_folder" / "plan.json";
    const Status saved = savePlan(samplePlan(folder / "bone.stl"), path);
    REQUIRE_FALSE(saved.ok());
    CHECK(saved.error().find("plan.json") != std::string::npos);
    CHECK(std::filesystem::is_empty(folder));
    // A target that is a folder is refused, and nothing is left beside it.
    std::filesystem::create_directory(folder / "taken.json");
    REQUIRE_FALSE(savePlan(samplePlan(folder / "bone.stl"), folder / "taken.json").ok());
    for (const auto& entry : std::filesystem::directory_iterator(folder)) {
        CHECK(entry.path().filename() == "taken.json");
    }
}

TEST_CASE("a threshold is a number in the plan: 'bone' and 300 give the same file, older text thresholds "
          "still read")
{
    const auto folder = freshFolder("threshold");
    // As the CLI and the viewer read the user's input: the words become numbers there.
    const float fromWord = parseThreshold("bone").value();
    const float fromNumber = parseThreshold("300").value();
    Plan plan = samplePlan(folder / "ct.nrrd");
    plan.meshIso = fromWord;
    REQUIRE(savePlan(plan, folder / "word.json").ok());
    plan.meshIso = fromNumber;
    REQUIRE(savePlan(plan, folder / "number.json").ok());
    CHECK(readText(folder / "word.json") == readText(folder / "number.json"));
    CHECK(readText(folder / "word.json").find(R"("iso": 300.0)") != std::string::npos);
    // A typed threshold is saved as typed, and reads back as the same float.
    plan.meshIso = 2.9f;
    REQUIRE(savePlan(plan, folder / "typed.json").ok());
    CHECK(readText(folder / "typed.json").find(R"("iso": 2.9,)") != std::string::npos);
    CHECK(loadPlan(folder / "typed.json")->meshIso == 2.9f);

    // A surface file has no threshold: the field is left out.
    plan.meshIso.reset();
    REQUIRE(savePlan(plan, folder / "surface.json").ok());
    CHECK(readText(folder / "surface.json").find("\"iso\"") == std::string::npos);

    // Plans saved when the threshold was text.
    const struct {
        const char* iso;
        std::optional<float> reads;
    } older[] = {{R"("bone")", boneHu}, {R"("dense-bone")", denseBoneHu}, {R"("2.9")", 2.9f}, {R"("")", {}}};
    for (const auto& old : older) {
        INFO(old.iso);
        writeText(folder / "old.json", R"({"version": 1, "mesh": {"path": "ct.nrrd", "iso": )" +
                                           std::string(old.iso) + R"(}, "plates": []})");
        const auto loaded = loadPlan(folder / "old.json");
        REQUIRE(loaded.ok());
        CHECK(loaded->meshIso == old.reads);
    }
}
