// The viewer's command line and the frame-time summary.
#include <doctest/doctest.h>

#include "app/model/frame_stats.h"
#include "app/window/viewer_options.h"

namespace platefit {

TEST_CASE("the viewer's command line with every option")
{
    auto parsed = parseViewerOptions(
        {"skull.stl", "--plate",  "M-4322", "--center",  "1.5,-2,30", "--angle", "-45",
         "--view",    "sagittal", "--size", "640x480",   "--frames",  "3",       "--screenshot",
         "out.png",   "--iso",    "2.9",    "--samples", "0",         "--spin",  "2"});
    REQUIRE(parsed.ok());
    const ViewerOptions& o = *parsed;
    REQUIRE(o.mesh);
    CHECK(*o.mesh == "skull.stl");
    CHECK_FALSE(o.plan);
    CHECK(o.plate == "M-4322");
    REQUIRE(o.centre);
    CHECK(o.centre->x == doctest::Approx(1.5));
    CHECK(o.centre->y == doctest::Approx(-2.0));
    CHECK(o.centre->z == doctest::Approx(30.0));
    REQUIRE(o.angle);
    CHECK(*o.angle == doctest::Approx(-45.0));
    CHECK(o.view == StartView::Left); // render's sagittal preset looks from the left
    CHECK(o.size == glm::ivec2(640, 480));
    CHECK(o.frames == 3);
    REQUIRE(o.screenshot);
    CHECK(*o.screenshot == "out.png");
    CHECK(o.iso == 2.9f);
    CHECK(o.samples == 0);
    CHECK(o.spin == doctest::Approx(2.0));
    CHECK(o.space == SurfaceSpace::Lps); // a surface file is LPS unless declared otherwise
}

TEST_CASE("--ras declares a RAS surface file, and the word thresholds become numbers")
{
    auto parsed = parseViewerOptions({"bone.stl", "--ras"});
    REQUIRE(parsed.ok());
    CHECK(parsed->space == SurfaceSpace::Ras);
    auto dense = parseViewerOptions({"ct.nrrd", "--iso", "dense-bone"});
    REQUIRE(dense.ok());
    CHECK(dense->iso == denseBoneHu);
}

TEST_CASE("no arguments: defaults, no mesh")
{
    auto parsed = parseViewerOptions({});
    REQUIRE(parsed.ok());
    CHECK_FALSE(parsed->mesh);
    CHECK_FALSE(parsed->plan);
    CHECK(parsed->frames == 0);
    CHECK(parsed->size == glm::ivec2(1280, 800));
    CHECK(parsed->view == StartView::All);
    CHECK(parsed->samples == 4);
}

TEST_CASE("a positional json file is the plan")
{
    auto parsed = parseViewerOptions({"case.json"});
    REQUIRE(parsed.ok());
    CHECK_FALSE(parsed->mesh);
    REQUIRE(parsed->plan);
    CHECK(*parsed->plan == "case.json");

    auto both = parseViewerOptions({"bone.obj", "--plan", "p.json"});
    REQUIRE(both.ok());
    CHECK(*both->mesh == "bone.obj");
    CHECK(*both->plan == "p.json");
}

TEST_CASE("view names map to patient directions")
{
    CHECK(parseStartView("coronal") == StartView::Anterior);
    CHECK(parseStartView("axial") == StartView::Superior);
    CHECK(parseStartView("posterior") == StartView::Posterior);
    CHECK(parseStartView("inferior") == StartView::Inferior);
    CHECK_FALSE(parseStartView("diagonal"));
}

TEST_CASE("mistakes are reported with the option's name")
{
    auto message = [](std::vector<std::string> args) {
        auto parsed = parseViewerOptions(args);
        REQUIRE_FALSE(parsed.ok());
        return parsed.error();
    };
    CHECK(message({"--center", "1,2"}).find("--center") != std::string::npos);
    CHECK(message({"--center", "1,2,3,4"}).find("--center") != std::string::npos);
    CHECK(message({"--center", "1,x,3"}).find("--center") != std::string::npos);
    CHECK(message({"--size", "100"}).find("--size") != std::string::npos);
    CHECK(message({"--size", "10x10"}).find("--size") != std::string::npos);
    CHECK(message({"--frames", "0"}).find("--frames") != std::string::npos);
    CHECK(message({"--view", "up"}).find("--view") != std::string::npos);
    CHECK(message({"--plate"}).find("needs a value") != std::string::npos);
    CHECK(message({"--bogus", "1"}).find("unknown option --bogus") != std::string::npos);
    CHECK(message({"--angle", "10"}).find("--center") != std::string::npos);
    CHECK(message({"--screenshot", "x.png"}).find("--frames") != std::string::npos);
    CHECK(message({"--spin", "3"}).find("--frames") != std::string::npos);
    CHECK(message({"--samples", "32"}).find("--samples") != std::string::npos);
    CHECK(message({"--iso", "soft"}).find("--iso") != std::string::npos);
    CHECK(message({"a.stl", "b.stl"}).find("more than one mesh") != std::string::npos);
    CHECK(message({"a.json", "--plan", "b.json"}).find("more than one plan") != std::string::npos);
}

TEST_CASE("frame statistics use the nearest rank")
{
    FrameStats stats;
    CHECK(stats.median() == 0.0);
    for (double t : {5.0, 1.0, 4.0, 2.0, 3.0, 10.0, 9.0, 8.0, 7.0, 6.0}) {
        stats.add(t);
    }
    CHECK(stats.count() == 10);
    CHECK(stats.median() == 5.0);
    CHECK(stats.percentile(90.0) == 9.0);
    CHECK(stats.percentile(100.0) == 10.0);
    CHECK(stats.percentile(0.0) == 1.0);
    CHECK(stats.summary() == "frames 10: median 5.0 ms, p90 9.0 ms, max 10.0 ms");
}

} // namespace platefit
