// `platefit bench` runs and prints its table (rows, not times), and its
// brute-force reference finds what the BVH finds.
#include <doctest/doctest.h>

#include "cli/bench/detail/bench_points.h"
#include "cli/bench/detail/brute_force_baseline.h"
#include "cli/cli.h"
#include "cli_runner.h"
#include "support/synthetic_surfaces.h"

using namespace platefit;
using test::contains;
using test::runPlatefit;

TEST_CASE("bench with one run prints every row")
{
    const auto folder = test::cliFolder("bench");
    const std::string mesh = test::writeMeshFile(test::sphereMesh(50.0f, 4), folder / "sphere.stl");
    const auto run = runPlatefit({"bench", "--mesh", mesh, "--runs", "1"});
    REQUIRE_MESSAGE(run.code == ExitOk, run.err);
    for (const char* row :
         {"load (read+clean+weld+normals)", "weld alone", "BVH build", "load + BVH", "baseline walk M-4322",
          "baseline cascade M-4322", "brute-force cascade M-4322", "implant M-4138", "implant M-4320",
          "implant M-4322", "invariants M-4322", "fit M-4322", "export M-4322", "brute force / BVH cascade",
          "export, plan of 1000 plates (whole command)", "shells of 1000 plates built (no file)",
          "template, plan of 4 plates (whole command)", "export of 1000 plates / of 1"}) {
        CHECK_MESSAGE(contains(run.out, row), row);
    }
    CHECK(contains(run.out, "5120 triangles"));
    CHECK(contains(run.out, "8 points"));

    const auto subdivided = runPlatefit({"bench", "--mesh", mesh, "--runs", "1", "--subdivide", "1"});
    REQUIRE_MESSAGE(subdivided.code == ExitOk, subdivided.err);
    CHECK(contains(subdivided.out, "20480 triangles (subdivided 1 times)"));
    CHECK(contains(subdivided.out, "subdivide x1 (once)"));

    CHECK(runPlatefit({"bench", "--mesh", mesh, "--runs", "0"}).code == ExitUsage);
    CHECK(runPlatefit({"bench", "--mesh", mesh, "--subdivide", "two"}).code == ExitUsage);
    CHECK(runPlatefit({"bench", "--mesh", (folder / "none.stl").string()}).code == ExitBadInput);
}

TEST_CASE("bench points lie on the surface and have room for the longest plate")
{
    const auto sphere = Surface::build(std::make_shared<const TriMesh>(test::sphereMesh(50.0f, 5))).value();
    const Catalog catalog = Catalog::builtin().value();
    CHECK(longestPlate(catalog).id == "M-4322");
    const auto points = benchPlacements(*sphere, catalog, 8);
    REQUIRE(points.size() == 8);
    for (std::size_t i = 0; i < points.size(); ++i) {
        CHECK(glm::length(points[i].centre) == doctest::Approx(50.0f).epsilon(1e-3));
        CHECK(glm::dot(points[i].normal, glm::normalize(points[i].centre)) > 0.999f);
        for (std::size_t j = 0; j < i; ++j) {
            CHECK(glm::length(points[i].centre - points[j].centre) > 10.0f);
        }
    }
    // Same points every time.
    CHECK(benchPlacements(*sphere, catalog, 8)[3].centre == points[3].centre);
}

TEST_CASE("the brute-force cascade hits where the BVH's pick does")
{
    const auto sphere = Surface::build(std::make_shared<const TriMesh>(test::sphereMesh(50.0f, 5))).value();
    const glm::vec3 normal = glm::normalize(glm::vec3(1, 2, 3));
    const Placement placement{50.0f * normal, normal, glm::normalize(glm::cross(normal, glm::vec3(0, 0, 1)))};
    const float half = 18.5f;
    const BruteForceBaseline brute = bruteForceCascade(sphere->mesh(), placement, half, 1.0f);
    CHECK(brute.regionTriangles > 0);
    CHECK(brute.regionTriangles < sphere->mesh().triangles.size() / 4);
    REQUIRE(brute.samples.size() == 37);
    for (std::size_t i = 0; i < brute.samples.size(); ++i) {
        const float offset = static_cast<float>(static_cast<int>(i) - 18);
        const Ray ray{placement.centre + offset * placement.direction + half * normal, -normal};
        const auto hit = sphere->pick(ray);
        REQUIRE(hit.has_value());
        CHECK(glm::length(hit->point - brute.samples[i].p) < 1e-3f);
        CHECK(glm::dot(hit->normal, brute.samples[i].n) > 0.9999f);
        CHECK(glm::length(brute.samples[i].p) == doctest::Approx(50.0f).epsilon(1e-3));
    }
    // Arc length grows along +D and is zero at the centre.
    CHECK(brute.samples[18].s == 0.0f);
    CHECK(brute.samples.back().s > 18.0f);
    CHECK(brute.samples.front().s < -18.0f);
}
