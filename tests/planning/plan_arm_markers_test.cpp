// A shaped plate's dragged arm ends in the plan file: plates[].arm_markers,
// holes numbered from 1, saved and read back equal; every bad field refused
// with a message naming it; a hole that ends no arm of its plate's layout
// refused once the catalog is known; a straight plate's arm markers (and a
// shaped plate's baseline markers) ignored by the builder.
#include <doctest/doctest.h>

#include <fstream>
#include <sstream>
#include <string>
#include <utility>

#include "planning/baseline_checks.h"
#include "planning/pipeline/plate_pipeline.h"
#include "planning/plan/plan.h"
#include "planning/plan/plan_frame.h"
#include "planning/plate_checks.h"
#include "support/synthetic_surfaces.h"
#include "support/test_files.h"

using namespace platefit;

namespace {

bool has(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

std::string readText(const std::filesystem::path& path)
{
    std::stringstream text;
    text << std::ifstream(path, std::ios::binary).rdbuf();
    return text.str();
}

// The plan of one Y5 plate whose arm_markers are `markers` (text as in the file).
std::string planWithArmMarkers(const std::string& markers)
{
    return R"({"version": 3, "mesh": {"path": "bone.stl"}, "plates": [{"plate": "Y5", "center": [0, 0, 0],)"
           R"( "direction": [1, 0, 0], "arm_markers": )" +
           markers + "}]}";
}

Expected<Plan> loadText(const std::string& text)
{
    const auto path = test::scratchDir("plan_arm_markers/case") / "plan.json";
    test::writeBytes(path, text);
    return loadPlan(path);
}

std::string errorOf(const std::string& text)
{
    const auto plan = loadText(text);
    REQUIRE_FALSE(plan.ok());
    return plan.error();
}

} // namespace

TEST_CASE("arm markers survive saving and loading, their holes numbered from 1 in the file")
{
    Plan plan;
    plan.meshPath = "bone.stl";
    PlannedPlate plate{"Y5", {1.0f, 2.0f, 3.0f}, {1.0f, 0.0f, 0.0f}, {}, BaselineMethod::Walk, 1.0f, true};
    plate.armMarkers = {{3, {5.25f, 4.5f, 3.0f}}, {0, {-12.0f, 0.5f, 3.0f}}};
    plan.plates = {plate,
                   PlannedPlate{"M-4138", {}, {0.0f, 1.0f, 0.0f}, {}, BaselineMethod::Walk, 1.0f, false}};
    const auto path = test::scratchDir("plan_arm_markers/round_trip") / "plan.json";
    REQUIRE(savePlan(plan, path).ok());
    CHECK(has(readText(path), R"("hole": 4)"));
    CHECK_FALSE(has(readText(path), R"("hole": 0)"));
    const auto loaded = loadPlan(path);
    REQUIRE(loaded.ok());
    REQUIRE(loaded->plates.size() == 2);
    CHECK(loaded->plates[0].armMarkers == plate.armMarkers);
    CHECK(loaded->plates[1].armMarkers.empty());
    CHECK_FALSE(has(readText(path), "\"arm_markers\": []")); // absent when there are none
}

TEST_CASE("bad arm markers say which field is wrong")
{
    const std::string at = "plates[0].arm_markers";
    const std::pair<std::string, std::string> cases[] = {
        {R"({"hole": 4})", at + " must be an array"},
        {R"([4])", at + "[0] must be an object {hole, position}"},
        {R"([{"hole": "4", "position": [0, 0, 0]}])", at + "[0].hole must be"},
        {R"([{"hole": 4.5, "position": [0, 0, 0]}])", at + "[0].hole must be"},
        {R"([{"position": [0, 0, 0]}])", at + "[0].hole"},
        {R"([{"hole": 0, "position": [0, 0, 0]}])", at + "[0].hole must be between 1 and 32"},
        {R"([{"hole": 33, "position": [0, 0, 0]}])", at + "[0].hole must be between 1 and 32"},
        {R"([{"hole": 4, "position": [0, 1e300, 0]}])", at + "[0].position[1] must be"},
        {R"([{"hole": 4, "position": [0, 0, 20000]}])", at + "[0].position[2] must be between"},
        {R"([{"hole": 4, "position": [0, 0]}])", at + "[0].position"},
        {R"([{"hole": 4, "position": "here"}])", at + "[0].position"},
    };
    for (const auto& [markers, message] : cases) {
        CAPTURE(markers);
        const std::string error = errorOf(planWithArmMarkers(markers));
        CHECK(has(error, message));
    }
    CHECK(loadText(planWithArmMarkers(R"([{"hole": 4, "position": [1, 2, 3]}])")).ok());
}

TEST_CASE("an arm marker must name an arm end of its plate's layout")
{
    const Catalog& catalog = test::builtinCatalog();
    // Y5: holes 1-2-3 the stem, 3 the junction, 4 and 5 the arms: the arm ends are 1, 4 and 5.
    CHECK(armEndHoles(catalog.find("Y5")->layout) == std::vector<int>{0, 3, 4});
    CHECK(armEndHoles(catalog.find("X4")->layout) == std::vector<int>{0, 1, 2, 3});
    const auto problemOf = [&](const std::string& markers) {
        const auto plan = loadText(planWithArmMarkers(markers));
        REQUIRE(plan.ok());
        return armMarkersProblem(*plan, catalog).value_or("");
    };
    CHECK(problemOf(R"([{"hole": 4, "position": [0, 0, 0]}, {"hole": 1, "position": [0, 0, 0]}])").empty());
    CHECK(problemOf(R"([{"hole": 3, "position": [0, 0, 0]}])") ==
          "plates[0].arm_markers: hole 3 is not an arm end of Y5 (its arm ends are holes 1, 4 and 5)");
    CHECK(has(problemOf(R"([{"hole": 2, "position": [0, 0, 0]}])"), "hole 2 is not an arm end of Y5"));
    CHECK(has(problemOf(R"([{"hole": 9, "position": [0, 0, 0]}])"), "hole 9 is not an arm end of Y5"));
    CHECK(problemOf(R"([{"hole": 4, "position": [0, 0, 0]}, {"hole": 4, "position": [1, 0, 0]}])") ==
          "plates[0].arm_markers: hole 4 has two markers");
    // The builder refuses them too, so a plan read without the check never builds a wrong arm.
    const auto plane = test::surfaceOf(test::planeMesh(80.0f, 1.0f));
    PlannedPlate planned{"Y5", {}, {1.0f, 0.0f, 0.0f}, {}, BaselineMethod::Walk, 1.0f, false};
    planned.armMarkers = {{2, {0.0f, 0.0f, 0.0f}}};
    const PlateGeometry built = computePlate(*plane, catalog, planned, true);
    CHECK_FALSE(built.implant);
    CHECK(has(built.problem, "hole 3 is not an arm end of Y5"));
}

TEST_CASE("a straight plate ignores arm markers, a shaped plate baseline markers")
{
    const Catalog& catalog = test::builtinCatalog();
    const auto plane = test::surfaceOf(test::planeMesh(80.0f, 1.0f));
    for (const std::string id : {"M-4138", "Y5"}) {
        CAPTURE(id);
        const PlannedPlate plain{id,   {1.0f, 1.0f, 0.0f}, {1.0f, 0.0f, 0.0f}, {}, BaselineMethod::Walk, 1.0f,
                                 false};
        PlannedPlate marked = plain;
        marked.armMarkers = {{1, {4.0f, 5.0f, 0.0f}}}; // hole 2: an arm end of neither
        marked.markers = {{6.0f, {7.0f, 4.0f, 0.0f}}};
        if (id == "Y5") {
            marked.armMarkers.clear();
        } else {
            marked.markers.clear();
        }
        Plan plan;
        plan.plates = {marked};
        CHECK_FALSE(armMarkersProblem(plan, catalog));
        const PlateGeometry a = test::buildAndCheck(*plane, plain), b = test::buildAndCheck(*plane, marked);
        REQUIRE(a.implant);
        REQUIRE(b.implant);
        REQUIRE(a.implant->rings.size() == b.implant->rings.size());
        for (std::size_t i = 0; i < a.implant->rings.size(); ++i) {
            CHECK(glm::distance(a.implant->rings[i].centre, b.implant->rings[i].centre) < 1e-5f);
        }
    }
}

TEST_CASE("moving an old plan into LPS moves its arm markers as its baseline markers")
{
    Plan plan;
    plan.frameRecorded = false; // saved before the frame was recorded: in the volume file's frame
    PlannedPlate plate{"Y5", {1.0f, 2.0f, 3.0f}, {1.0f, 0.0f, 0.0f}, {}, BaselineMethod::Walk, 1.0f, false};
    plate.armMarkers = {{3, {4.0f, 5.0f, 6.0f}}};
    plate.markers = {{6.0f, {4.0f, 5.0f, 6.0f}}};
    plan.plates = {plate};
    Volume ras;
    ras.lpsFromFile = {-1.0f, -1.0f, 1.0f};
    Bone bone;
    bone.volume = BoneVolume{std::make_shared<const Volume>(ras), {}, ""};
    REQUIRE(movePlanIntoLps(plan, bone));
    CHECK(plan.plates[0].armMarkers[0].position == glm::vec3(-4.0f, -5.0f, 6.0f));
    CHECK(plan.plates[0].armMarkers[0].position == plan.plates[0].markers[0].position);
}
