// A place on the real skull (../shared/data/skull_yahoo.stl), when it exists, and
// the fit's time there as bench reports it.
#include <doctest/doctest.h>

#include <cmath>
#include <filesystem>
#include <optional>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

#include "cli/bench/detail/bench_points.h"
#include "cli/cli.h"
#include "cli_runner.h"

using namespace platefit;

TEST_CASE("placing each plate on the skull succeeds with a closed shell")
{
    const std::filesystem::path skull = std::filesystem::path(PLATEFIT_SHARED_DATA_DIR) / "skull_yahoo.stl";
    if (!std::filesystem::exists(skull)) {
        MESSAGE("skipped: " << skull.string() << " is not there");
        return;
    }
    const auto loaded = loadMesh(skull);
    REQUIRE(loaded.ok());
    const auto surface = Surface::build(std::make_shared<const TriMesh>(loaded->mesh)).value();
    const Catalog catalog = Catalog::builtin().value();
    const auto points = benchPlacements(*surface, catalog, 3);
    REQUIRE(points.size() == 3);
    for (const Placement& point : points) {
        for (const PlateSpec& plate : catalog.plates()) {
            if (!plate.straight()) {
                continue; // a shaped plate is laid arm by arm (issue 22): its builder's tests
            }
            const std::string centre = std::to_string(point.centre.x) + "," + std::to_string(point.centre.y) +
                                       "," + std::to_string(point.centre.z);
            const auto run = test::runPlatefit(
                {"place", "--mesh", skull.string(), "--plate", plate.id, "--center", centre, "--json", "-"});
            REQUIRE_MESSAGE(run.code == ExitOk, run.err);
            const auto report = nlohmann::json::parse(run.out);
            CHECK(report["closed"] == true);
            CHECK(report["rings"].size() == static_cast<std::size_t>(plate.holes()));
        }
    }
}

// A benchmark's row, not a timed test: the figure is printed, never held to a
// wall-clock limit (the README quotes bench's medians).
TEST_CASE("bench reports the fit of an M-4322 on the skull")
{
    const std::filesystem::path skull = std::filesystem::path(PLATEFIT_SHARED_DATA_DIR) / "skull_yahoo.stl";
    if (!std::filesystem::exists(skull)) {
        MESSAGE("skipped: " << skull.string() << " is not there");
        return;
    }
    const auto run = test::runPlatefit({"bench", "--mesh", skull.string(), "--runs", "3"});
    REQUIRE_MESSAGE(run.code == ExitOk, run.err);
    // The row: "fit M-4322   <median ms>   <samples>".
    std::istringstream lines(run.out);
    std::string line;
    std::optional<double> median;
    while (std::getline(lines, line)) {
        if (line.rfind("fit M-4322 ", 0) == 0) {
            median = std::stod(line.substr(std::string("fit M-4322 ").size()));
        }
    }
    REQUIRE_MESSAGE(median.has_value(), run.out);
    MESSAGE("fit M-4322 on the skull: " << *median << " ms (median)");
    CHECK(*median > 0.0);
}

TEST_CASE("a mandibular midline fracture on the skull: the pair of plates across it, two screws a side")
{
    const std::filesystem::path skull = std::filesystem::path(PLATEFIT_SHARED_DATA_DIR) / "skull_yahoo.stl";
    if (!std::filesystem::exists(skull)) {
        MESSAGE("skipped: " << skull.string() << " is not there");
        return;
    }
    // The skull is mirror-symmetric about x = 0, so a line drawn on the chin in
    // that plane has its tangent in it and the bone's normal there too: a plate
    // perpendicular to it runs along x, with its holes two and two either side.
    const auto run = test::runPlatefit({"place", "--mesh", skull.string(), "--plate", "M-4138", "--across",
                                        "0,-74,-102:0,-77,-90:0,-78,-80", "--center", "0,-77,-86",
                                        "--parallel", "-10", "--json", "-"});
    REQUIRE_MESSAGE(run.code == ExitOk, run.err);
    const auto report = nlohmann::json::parse(run.out);
    const auto centreOf = [](const nlohmann::json& plate) {
        return glm::vec3(plate["center"][0].get<float>(), plate["center"][1].get<float>(),
                         plate["center"][2].get<float>());
    };
    for (const nlohmann::json* plate : {&report, &report["parallel"]}) {
        CHECK(std::abs((*plate)["direction"][0].get<float>()) > std::cos(glm::radians(2.0f)));
        CHECK(std::abs((*plate)["center"][0].get<float>()) < 0.5f);
        CHECK((*plate)["fit"]["holes_per_side"] == nlohmann::json::array({2, 2}));
        int negative = 0;
        for (const auto& ring : (*plate)["rings"]) {
            negative += ring["center"][0].get<float>() < 0.0f ? 1 : 0;
        }
        CHECK(negative == 2);
    }
    // 10 mm along the line, toward its first (lower) point: a chord a little shorter.
    const glm::vec3 apart = centreOf(report["parallel"]) - centreOf(report);
    CHECK(glm::length(apart) > 9.0f);
    CHECK(glm::length(apart) <= 10.01f);
    CHECK(apart.z < -8.0f);
}

// The temporal fossa behind the zygomatic arch (issue 20): a concave corner of
// about 80 deg within one bar, where the builder of 3b65807 folded an M-4138
// (rings 16.0 and 15.2 mm apart). Whatever the builder does there, place never
// hands out a plate that is not physical: it is refused (exit 4, the plate and
// the broken invariant named, nothing written) or it passed the check.
TEST_CASE("on the skull's temporal fossa, place writes a physical plate or refuses it as a defect")
{
    const std::filesystem::path skull = std::filesystem::path(PLATEFIT_SHARED_DATA_DIR) / "skull_yahoo.stl";
    if (!std::filesystem::exists(skull)) {
        MESSAGE("skipped: " << skull.string() << " is not there");
        return;
    }
    const auto folder = test::cliFolder("place_fossa");
    const auto out = folder / "plate.stl";
    std::filesystem::remove(out);
    const auto run =
        test::runPlatefit({"place", "--mesh", skull.string(), "--plate", "M-4138", "--center",
                           "57.86,0.79,-3.09", "--angle", "261.6", "--out", out.string(), "--json", "-"});
    const auto report = nlohmann::json::parse(run.out);
    if (run.code == ExitOk) {
        CHECK_FALSE(report.contains("defect"));
        CHECK(report["closed"] == true);
        CHECK(std::filesystem::exists(out));
        return;
    }
    CHECK(run.code == ExitPlacementFailed);
    CHECK(test::contains(run.err,
                         "M-4138 is not a physical plate (a defect of the builder, please report it): "));
    REQUIRE(report.contains("defect"));
    CHECK(test::contains(report["problem"].get<std::string>(), "not a physical plate"));
    CHECK(report["rings"].empty());
    CHECK_FALSE(std::filesystem::exists(out));
}
