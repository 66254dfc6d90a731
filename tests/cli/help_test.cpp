// Help and dispatch (the catalog listing: plates_test).
#include <doctest/doctest.h>

#include <filesystem>

#include "cli/cli.h"
#include "cli_runner.h"

using namespace platefit;
using test::contains;
using test::runPlatefit;

TEST_CASE("help lists every subcommand and each has its own usage")
{
    for (const auto& words : {std::vector<std::string>{"help"}, {"--help"}, {"-h"}}) {
        const auto run = runPlatefit(words);
        CHECK(run.code == ExitOk);
        for (const Subcommand& command : subcommands()) {
            CHECK(contains(run.out, "  " + std::string(command.name)));
        }
    }
    for (const Subcommand& command : subcommands()) {
        const std::string name(command.name);
        const auto run = runPlatefit({name, "--help"});
        CHECK(run.code == ExitOk);
        CHECK(contains(run.out, "usage: platefit " + name));
        CHECK(runPlatefit({"help", name}).out == run.out);
    }
    CHECK(contains(runPlatefit({"place", "--help"}).out, "--mesh FILE"));
    CHECK(contains(runPlatefit({"export", "--help"}).out, "PLATES_1_M-4322.stl"));
}

TEST_CASE("subcommands are told from other first arguments")
{
    CHECK(isSubcommand("place"));
    CHECK(isSubcommand("export"));
    CHECK(isSubcommand("bench"));
    CHECK(isSubcommand("plates"));
    CHECK(isSubcommand("--help"));
    CHECK_FALSE(isSubcommand("skull.stl"));
    CHECK_FALSE(isSubcommand("--frames"));
    const auto unknown = runPlatefit({"plase"});
    CHECK(unknown.code == ExitUsage);
    CHECK(contains(unknown.err, "no subcommand 'plase'"));
    CHECK(runPlatefit({}).code == ExitUsage);
}

TEST_CASE("--version prints the project's version, with the commit when built from a checkout")
{
    CHECK(isSubcommand("--version"));
    const auto run = runPlatefit({"--version"});
    CHECK(run.code == ExitOk);
    CHECK(run.err.empty());
    const std::string expected = "platefit " PLATEFIT_PROJECT_VERSION;
    REQUIRE(run.out.starts_with(expected));
    const std::string commit = run.out.substr(expected.size());
    if (std::filesystem::exists(std::filesystem::path(PLATEFIT_SOURCE_DIR) / ".git")) {
        CHECK(commit.starts_with(" (git "));
        CHECK(commit.ends_with(")\n"));
        CHECK(commit.size() >= std::string(" (git 1234567)\n").size());
    } else {
        CHECK(commit == "\n");
    }
    CHECK(contains(runPlatefit({"--help"}).out, "platefit --version"));
}
