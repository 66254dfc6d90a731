// A place on the real skull (../shared/data/skull_yahoo.stl), when it exists, and
// the fit's time there as bench reports it.
#include <doctest/doctest.h>

#include <filesystem>
#include <optional>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

#include "cli/bench_points.h"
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
            const std::string center = std::to_string(point.center.x) + "," + std::to_string(point.center.y) +
                                       "," + std::to_string(point.center.z);
            const auto run = test::runPlatefit({"place", "--mesh", skull.string(), "--plate", plate.article,
                                                "--center", center, "--json", "-"});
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
