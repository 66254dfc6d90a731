// A place on the real skull (../shared/data/skull_yahoo.stl), when it exists.
#include <doctest/doctest.h>

#include <filesystem>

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
