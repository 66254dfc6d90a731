// `platefit fragments`, `platefit reduce` and `export --bone` on bones made on
// purpose: a blob symmetric about a tilted plane with a piece of it cut free and
// displaced, and two closed pieces.
#include <doctest/doctest.h>

#include <cmath>
#include <fstream>
#include <tuple>

#include "cli_runner.h"
#include "planning/bone/surface.h"
#include "planning/fragments/fragment_poses.h"
#include "support/fragment_shapes.h"
#include "support/synthetic_surfaces.h"
#include "support/test_meshes.h"

namespace platefit {

namespace {

nlohmann::json readJson(const std::filesystem::path& path)
{
    std::ifstream in(path);
    return nlohmann::json::parse(in);
}

// The reduced bone `export --bone` writes for the plan, with one kept plate added (export needs one).
TriMesh exportedBone(const std::filesystem::path& plan, const std::string& plate, const glm::vec3& centre)
{
    nlohmann::json document = readJson(plan);
    document["plates"] = nlohmann::json::array({{{"plate", plate},
                                                 {"center", {centre.x, centre.y, centre.z}},
                                                 {"direction", {1.0, 0.0, 0.0}},
                                                 {"kept", true}}});
    std::ofstream(plan) << document.dump(2);
    const auto out = plan.parent_path() / "bone_out.stl";
    const auto exported = test::runPlatefit({"export", "--plan", plan.string(), "--bone", out.string()});
    REQUIRE_MESSAGE(exported.code == 0, exported.err);
    auto written = loadMesh(out);
    REQUIRE(written);
    return std::move(written->mesh);
}

} // namespace

TEST_CASE("fragments lists the bone's pieces, the largest first")
{
    const auto folder = test::cliFolder("fragments");
    const test::DisplacedBlob bone = test::displacedBlob();
    const auto mesh = test::writeMeshFile(bone.displaced, folder / "bone.stl");
    const auto run = test::runPlatefit({"fragments", "--mesh", mesh, "--json", (folder / "f.json").string()});
    REQUIRE_MESSAGE(run.code == 0, run.err);
    CHECK(test::contains(run.out, "2 fragments"));
    const auto listed = readJson(folder / "f.json")["fragments"];
    REQUIRE(listed.size() == 2);
    CHECK(listed[0]["index"] == 1);
    CHECK(listed[0]["triangles"].get<std::size_t>() > listed[1]["triangles"].get<std::size_t>());
    CHECK(listed[0]["triangles"].get<std::size_t>() + listed[1]["triangles"].get<std::size_t>() ==
          bone.displaced.triangles.size());
    // The piece lies about the site it was cut around (4 mm off it, displaced).
    CHECK(glm::length(test::vec3Of(listed[1]["centre"]) - bone.site) < 12.0f);
}

TEST_CASE("reduce --align-mirror brings a displaced piece back within 0.3 mm, and the plan opens on it")
{
    const auto folder = test::cliFolder("reduce");
    const test::DisplacedBlob bone = test::displacedBlob();
    const auto mesh = test::writeMeshFile(bone.displaced, folder / "bone.stl");
    const auto reduced = folder / "reduced.stl", report = folder / "r.json", plan = folder / "plan.json";
    const auto run = test::runPlatefit(
        {"reduce", "--mesh", mesh, "--fragment-at",
         std::to_string(bone.site.x) + "," + std::to_string(bone.site.y) + "," + std::to_string(bone.site.z),
         "--align-mirror", "--out", reduced.string(), "--json", report.string(), "--save-plan",
         plan.string()});
    REQUIRE_MESSAGE(run.code == 0, run.err);
    CHECK(test::contains(run.out, "mirror plane: through"));

    const auto home = Surface::build(std::make_shared<const TriMesh>(bone.home));
    REQUIRE(home);
    const auto written = loadMesh(reduced);
    REQUIRE(written);
    // Before, the piece stood 4 mm and more off its place; now it is back in it.
    CHECK(test::rmsFromHome(bone.home, bone.displaced, bone.piece) > 4.0);
    CHECK(test::rmsFromHome(bone.home, written->mesh, bone.piece) < 0.3);

    const auto r = readJson(report);
    REQUIRE(r["fragments"].size() == 2);
    CHECK(r["fragments"][1]["selected"] == true);
    CHECK(r["fragments"][0]["selected"] == false);
    CHECK(r["fragments"][1]["rmse_mm"].get<double>() < 0.3);
    CHECK(r["fragments"][1]["motion_deg"].get<double>() == doctest::Approx(8.0).epsilon(0.05));
    CHECK(r["fragments"][0]["motion_mm"].get<double>() == 0.0);
    const glm::dvec3 normal(test::vec3Of(r["mirror_plane"]["normal"]));
    CHECK(glm::dot(normal, test::blobPlacement().rotation * glm::dvec3(1, 0, 0)) >
          std::cos(0.5 * 3.14159265 / 180.0));
    for (const char* timing : {"load", "fragments", "mirror_plane", "align", "write"}) {
        CHECK(r["timings_ms"][timing].get<double>() >= 0.0);
    }

    // The saved plan, with a plate placed on the moved piece: the plate sits on it where it went.
    nlohmann::json document = readJson(plan);
    REQUIRE(document["fragments"].size() == 1);
    // The plan keeps how well the alignment put it there.
    CHECK(document["fragments"][0]["rmse_mm"].get<double>() == doctest::Approx(r["fragments"][1]["rmse_mm"].get<double>()));
    const auto onPiece = (*home)->closestPoint(bone.site);
    REQUIRE(onPiece);
    const glm::vec3 across = glm::normalize(glm::cross(onPiece->normal, glm::vec3(0.0f, 0.0f, 1.0f)));
    document["plates"] =
        nlohmann::json::array({{{"plate", "M-4320"},
                                {"center", {onPiece->point.x, onPiece->point.y, onPiece->point.z}},
                                {"direction", {across.x, across.y, across.z}},
                                {"markers", nlohmann::json::array()},
                                {"method", "walk"},
                                {"accuracy", 1.0},
                                {"kept", true}}});
    std::ofstream(plan) << document.dump(2);
    const auto exported =
        test::runPlatefit({"export", "--plan", plan.string(), "--json", (folder / "plates.json").string(),
                           "--bone", (folder / "bone_out.stl").string()});
    REQUIRE_MESSAGE(exported.code == 0, exported.err);
    const auto reducedSurface = Surface::build(std::make_shared<const TriMesh>(written->mesh));
    REQUIRE(reducedSurface);
    const auto rings = readJson(folder / "plates.json")["plates"][0]["rings"];
    REQUIRE(rings.size() == 4);
    for (const auto& ring : rings) {
        const glm::vec3 centre = test::vec3Of(ring["center"]);
        const auto hit = (*reducedSurface)->closestPoint(centre);
        REQUIRE(hit);
        CHECK(hit->distance - ring["gap_mm"].get<float>() < 0.05f);
    }
    const auto boneOut = loadMesh(folder / "bone_out.stl");
    REQUIRE(boneOut);
    CHECK(test::rmsFromHome(bone.home, boneOut->mesh, bone.piece) < 0.3);

    // On a bone of two fragments the plate's screws are counted in each: every hole on bone once.
    const auto fit = readJson(folder / "plates.json")["plates"][0]["fit"];
    REQUIRE(fit.contains("screws_per_fragment"));
    int counted = 0, onBone = 0;
    for (const auto& entry : fit["screws_per_fragment"]) {
        CHECK((entry["fragment"] == 1 || entry["fragment"] == 2));
        counted += entry["screws"].get<int>();
    }
    for (const auto& ring : rings) {
        onBone += ring["on_bone"].get<bool>() ? 1 : 0;
    }
    CHECK(counted == onBone);
}

TEST_CASE("export --bone writes one closed shell per fragment, each in its new place")
{
    const auto folder = test::cliFolder("reduce_bone");
    const TriMesh two =
        test::joinedMesh(test::boxMesh({0, 0, 0}, {20, 20, 20}), test::boxMesh({40, 0, 0}, {44, 4, 4}));
    const auto mesh = test::writeMeshFile(two, folder / "two.stl");
    const auto plan = folder / "plan.json";
    const auto run = test::runPlatefit({"reduce", "--mesh", mesh, "--fragment", "2", "--move",
                                        "0,0,90,-10,0,5", "--save-plan", plan.string()});
    REQUIRE_MESSAGE(run.code == 0, run.err);
    const TriMesh written = exportedBone(plan, "M-4320", {10.0f, 10.0f, 20.0f});
    const ShellCheck shells = checkShell(written);
    CHECK(shells.components == 2);
    CHECK(shells.closedOutward());
    const std::vector<Fragment> pieces = findFragments(written);
    REQUIRE(pieces.size() == 2);
    // Turned 90 degrees about z about its centre (42, 2, 2), then moved by (-10, 0, 5).
    CHECK(pieces[1].box.min.x == doctest::Approx(30.0f));
    CHECK(pieces[1].box.max.x == doctest::Approx(34.0f));
    CHECK(pieces[1].box.min.z == doctest::Approx(5.0f));
    CHECK(pieces[1].volume == doctest::Approx(64.0));
    CHECK(pieces[0].box.max.x == doctest::Approx(20.0f));

    // A mirror plane through three points: x = 5, its normal toward +x.
    const auto planeRun =
        test::runPlatefit({"reduce", "--mesh", mesh, "--mirror-plane", "5,0,0:5,0,1:5,1,0", "--json", "-"});
    REQUIRE_MESSAGE(planeRun.code == 0, planeRun.err);
    const auto plane = nlohmann::json::parse(planeRun.out)["mirror_plane"];
    CHECK(glm::length(test::vec3Of(plane["normal"]) - glm::vec3(1.0f, 0.0f, 0.0f)) < 1e-6f);
    CHECK(test::vec3Of(plane["point"]).x == doctest::Approx(5.0f));
    CHECK(plane["rms_mm"].is_null());
}

TEST_CASE("reduce refuses bad options and plans with bad fragments, naming the problem")
{
    const auto folder = test::cliFolder("reduce_bad");
    const auto mesh = test::writeMeshFile(test::displacedBlob().displaced, folder / "bone.stl");
    const auto out = (folder / "out.stl").string();
    const std::vector<std::pair<std::vector<std::string>, std::string>> cases{
        {{"--fragment", "3", "--out", out}, "the bone has 2 fragments"},
        {{"--fragment", "0", "--out", out}, "--fragment"},
        {{"--fragment", "2", "--move", "1,2,3", "--out", out}, "expected RX,RY,RZ,TX,TY,TZ"},
        {{"--fragment", "2", "--move", "200,0,0,0,0,0", "--out", out}, "--move turn X must be between"},
        {{"--fragment", "2", "--move", "0,0,0,0,0,1e6", "--out", out}, "--move shift Z must be between"},
        {{"--fragment", "2", "--mirror-plane", "0,0,0:0,0,0", "--out", out}, "normal has no length"},
        {{"--fragment", "2", "--mirror-plane", "left", "--out", out}, "expected auto, X,Y,Z:NX,NY,NZ"},
        {{"--fragment", "2", "--mirror-plane", "0,0,0:1,1,1:2,2,2", "--out", out}, "lie on one line"},
        {{"--align-mirror", "--out", out}, "which fragment moves?"},
        {{"--fragment", "1", "--fragment-at", "0,0,0", "--out", out}, "give one"},
        {{"--fragment", "2"}, "--out, --json or --save-plan is required"},
        {{"--fragment-at", "500,0,0", "--out", out}, "no surface within"},
    };
    for (const auto& [options, message] : cases) {
        std::vector<std::string> words{"reduce", "--mesh", mesh};
        words.insert(words.end(), options.begin(), options.end());
        const auto run = test::runPlatefit(words);
        CAPTURE(run.err);
        CHECK(run.code == 2);
        CHECK(test::contains(run.err, message));
    }

    // A plan whose fragment is not the bone's: refused when it opens, the fragment named.
    const auto plan = folder / "plan.json";
    REQUIRE(test::runPlatefit({"reduce", "--mesh", mesh, "--fragment", "2", "--move", "0,0,0,1,0,0",
                               "--save-plan", plan.string()})
                .code == 0);
    nlohmann::json document = readJson(plan);
    document["fragments"][0]["select"]["triangles"] = 7;
    document["plates"] = nlohmann::json::array({{{"plate", "M-4320"},
                                                 {"center", {0.0, 0.0, 40.0}},
                                                 {"direction", {1.0, 0.0, 0.0}},
                                                 {"kept", true}}});
    std::ofstream(plan) << document.dump(2);
    const auto refused = test::runPlatefit({"export", "--plan", plan.string(), "--out", out});
    CHECK(refused.code == 3);
    CHECK(test::contains(refused.err, "fragments[0]: fragment 2 of the bone has"));
    CHECK(test::contains(refused.err, "the plan's 7"));
}


TEST_CASE("--split cuts the bone along a line first: its sides are fragments, moved and exported as planned")
{
    const auto folder = test::cliFolder("reduce_split");
    const auto mesh = test::writeMeshFile(test::splittableBar(), folder / "bar.stl");
    const std::string across = "0.3,-4,6:0.3,4,6"; // over the bar's top at x = 0.3, on past its sides
    const auto listed = test::runPlatefit({"fragments", "--mesh", mesh, "--split", across, "--json", "-"});
    REQUIRE_MESSAGE(listed.code == 0, listed.err);
    const auto pieces = nlohmann::json::parse(listed.out)["fragments"];
    REQUIRE(pieces.size() == 2);
    // One each side of the cut, whose plane both meet.
    const std::size_t right = test::vec3Of(pieces[0]["box"]["min"]).x > 0.0f ? 0 : 1;
    CHECK(test::vec3Of(pieces[right]["box"]["min"]).x == doctest::Approx(0.3f).epsilon(1e-4));
    CHECK(test::vec3Of(pieces[1 - right]["box"]["max"]).x == doctest::Approx(0.3f).epsilon(1e-4));

    const auto plan = folder / "plan.json";
    const auto moved = test::runPlatefit({"reduce", "--mesh", mesh, "--split", across, "--fragment",
                                          std::to_string(right + 1), "--move", "0,0,0,5,0,0", "--save-plan",
                                          plan.string()});
    REQUIRE_MESSAGE(moved.code == 0, moved.err);
    const nlohmann::json document = readJson(plan);
    REQUIRE(document["fractures"].size() == 1);
    CHECK(document["fractures"][0]["splits_bone"] == true);
    const std::vector<Fragment> parts = findFragments(exportedBone(plan, "M-4138", {-10.0f, 0.0f, 6.0f}));
    REQUIRE(parts.size() == 2);
    // The right side, from x = 0.3 to 20, moved 5 mm along x; the left one where it was.
    const std::size_t shifted = parts[0].box.min.x > 0.0f ? 0 : 1;
    CHECK(parts[shifted].box.min.x == doctest::Approx(5.3f).epsilon(1e-4));
    CHECK(parts[shifted].box.max.x == doctest::Approx(25.0f).epsilon(1e-4));
    CHECK(parts[1 - shifted].box.min.x == doctest::Approx(-20.0f));
    CHECK(parts[1 - shifted].box.max.x == doctest::Approx(0.3f).epsilon(1e-4));
}

TEST_CASE("--split refuses a line it cannot use, naming why")
{
    const auto folder = test::cliFolder("reduce_split_bad");
    const auto mesh = test::writeMeshFile(test::splittableBar(), folder / "bar.stl");
    const std::vector<std::tuple<std::string, int, std::string>> cases{
        {"0.3,-1,6:0.3,1,6", 4, "the line cuts nothing"},
        {"0.3,-4,6", 2, "--split: a line of 2 to 1000 points"},
        {"0.3,-4:0.3,4,6", 2, "--split point 1"},
        {"0.3,-4,6:1e9,4,6", 2, "--split point 2"},
        {"300,-4,6:300,4,6", 4, "no surface within"},
    };
    for (const auto& [line, code, message] : cases) {
        const auto run = test::runPlatefit({"fragments", "--mesh", mesh, "--split", line});
        CAPTURE(line);
        CAPTURE(run.err);
        CHECK(run.code == code);
        CHECK(test::contains(run.err, message));
    }
}

} // namespace platefit
