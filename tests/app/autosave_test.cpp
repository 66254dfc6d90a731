// Autosave: where it goes (beside the plan, beside the bone before a first
// save, the state folder when the folder cannot be written), when it is due
// (30 s after the first change, not put off by later ones), that a restore is
// offered only when the autosave is newer than the plan, and that an autosave
// reopened gives back the plan it was written from.
#include <doctest/doctest.h>

#include <sys/stat.h>
#include <unistd.h>

#include "app/model/autosave.h"
#include "app_fixtures.h"
#include "support/test_files.h"

namespace platefit {
namespace {

using namespace std::chrono_literals;
using test::planOnPlane;
using test::planText;

void touch(const std::filesystem::path& path, std::filesystem::file_time_type time)
{
    test::writeBytes(path, "{}");
    std::filesystem::last_write_time(path, time);
}

} // namespace

TEST_CASE("the autosave goes beside the plan, or beside the bone before a first save")
{
    const AutosavePlaces places = autosavePlaces("/cases/jaw/case_plan.json", "/state/platefit");
    CHECK(places.beside == std::filesystem::path("/cases/jaw/case_plan.autosave.json"));
    CHECK(places.fallback.parent_path() == std::filesystem::path("/state/platefit"));
    const std::string name = places.fallback.filename().string();
    CHECK(name.starts_with("case_plan-"));
    CHECK(name.ends_with(".autosave.json"));

    CHECK(defaultPlanPath("/cases/jaw/skull.stl") == std::filesystem::path("/cases/jaw/skull_plan.json"));
    CHECK(autosavePlaces(defaultPlanPath("/cases/jaw/skull.stl"), "/state").beside ==
          std::filesystem::path("/cases/jaw/skull_plan.autosave.json"));

    // The same plan always finds the same fallback; a plan of the same name elsewhere has its own.
    CHECK(autosavePlaces("/cases/jaw/case_plan.json", "/state/platefit").fallback == places.fallback);
    CHECK(autosavePlaces("/cases/other/case_plan.json", "/state/platefit").fallback != places.fallback);
    CHECK(autosavePlaces("/cases/jaw/case_plan.json", "").fallback.empty());
}

TEST_CASE("the state folder is $XDG_STATE_HOME/platefit, else ~/.local/state/platefit")
{
    CHECK(stateFolder("/xdg/state", "/home/surgeon") == std::filesystem::path("/xdg/state/platefit"));
    CHECK(stateFolder(nullptr, "/home/surgeon") ==
          std::filesystem::path("/home/surgeon/.local/state/platefit"));
    CHECK(stateFolder("", "/home/surgeon") == std::filesystem::path("/home/surgeon/.local/state/platefit"));
    CHECK(stateFolder("relative/state", "/home/surgeon") ==
          std::filesystem::path("/home/surgeon/.local/state/platefit")); // the XDG rules ignore it
    CHECK(stateFolder(nullptr, nullptr).empty());
}

TEST_CASE(
    "the autosave is written beside the plan, or in the state folder when that folder cannot be written")
{
    const auto folder = test::scratchDir("autosave_write");
    AppState state(test::builtinCatalog());
    planOnPlane(state, folder);
    const std::string plan = planText(state, folder / "reference.json");

    Autosave autosave(folder / "state" / "platefit");
    autosave.follow(defaultPlanPath(state.bone().source.path));
    auto written = autosave.write(state.toPlan());
    REQUIRE(written.ok());
    CHECK(*written == folder / "plane_plan.autosave.json");
    CHECK_FALSE(std::filesystem::exists(autosave.places().fallback));
    // Reopened, the autosave is the plan it was written from.
    AppState reopened(test::builtinCatalog());
    REQUIRE(reopened.openPlan(*written, std::nullopt, nullptr).ok());
    CHECK(planText(reopened, folder / "reference.json") == plan);
    autosave.remove();
    CHECK_FALSE(std::filesystem::exists(folder / "plane_plan.autosave.json"));

    // A "folder" that is a file: not even root can write into it.
    test::writeBytes(folder / "not_a_folder", "");
    autosave.follow(folder / "not_a_folder" / "case_plan.json");
    written = autosave.write(state.toPlan());
    REQUIRE(written.ok());
    CHECK(*written == autosave.places().fallback);
    CHECK(written->parent_path() == folder / "state" / "platefit"); // created when needed
    REQUIRE(reopened.openPlan(*written, std::nullopt, nullptr).ok());
    CHECK(planText(reopened, folder / "reference.json") == plan);
    CHECK(autosaveToRestore(autosave.places(), folder / "not_a_folder" / "case_plan.json") == *written);
    autosave.remove();
    CHECK_FALSE(std::filesystem::exists(*written));

    // A folder without write permission (root may write anyway, so only as another user).
    std::filesystem::create_directories(folder / "read_only");
    ::chmod((folder / "read_only").c_str(), 0555);
    if (::geteuid() != 0) {
        autosave.follow(folder / "read_only" / "case_plan.json");
        written = autosave.write(state.toPlan());
        REQUIRE(written.ok());
        CHECK(*written == autosave.places().fallback);
    } else {
        MESSAGE("running as root: the read-only folder case is covered by the file-as-folder one");
    }
    ::chmod((folder / "read_only").c_str(), 0755);

    // Neither place writable: an error naming both, and no state folder made up.
    Autosave nowhere(folder / "not_a_folder" / "state");
    nowhere.follow(folder / "not_a_folder" / "case_plan.json");
    auto failed = nowhere.write(state.toPlan());
    REQUIRE_FALSE(failed.ok());
    CHECK(failed.error().find("case_plan.autosave.json") != std::string::npos);
    CHECK(failed.error().find((folder / "not_a_folder" / "state").string()) != std::string::npos);
}

TEST_CASE("an autosave is due 30 s after the first change; later changes do not put it off")
{
    Autosave autosave("");
    const Autosave::Clock::time_point start{};
    CHECK_FALSE(autosave.due(start + 1h)); // nothing changed
    autosave.changed(start);
    CHECK_FALSE(autosave.due(start + 29s));
    autosave.changed(start + 20s);
    CHECK(autosave.due(start + 30s));
    autosave.settled(); // written (or saved)
    CHECK_FALSE(autosave.due(start + 31s));
    autosave.changed(start + 40s);
    CHECK_FALSE(autosave.due(start + 69s));
    CHECK(autosave.due(start + 70s));
}

TEST_CASE("a restore is offered only when the autosave is newer than the plan")
{
    const auto folder = test::scratchDir("autosave_restore");
    const auto plan = folder / "case_plan.json";
    const AutosavePlaces places = autosavePlaces(plan, folder / "state");
    std::filesystem::create_directories(folder / "state");
    const auto now = std::filesystem::file_time_type::clock::now();

    CHECK_FALSE(autosaveToRestore(places, plan).has_value()); // no autosave at all
    touch(places.beside, now - 10min);
    CHECK(autosaveToRestore(places, plan) == places.beside); // no plan file yet: a first save never came
    touch(plan, now - 5min);
    CHECK_FALSE(autosaveToRestore(places, plan).has_value()); // saved since
    touch(places.beside, now - 1min);
    CHECK(autosaveToRestore(places, plan) == places.beside);
    touch(places.fallback, now); // the newer of the two places
    CHECK(autosaveToRestore(places, plan) == places.fallback);
    touch(plan, now + 1min);
    CHECK_FALSE(autosaveToRestore(places, plan).has_value());
}

} // namespace platefit
