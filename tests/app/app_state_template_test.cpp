// The viewer's Export template, without a window: the file it writes for the
// kept plates is the one `platefit template` writes from the plan saved at
// the same moment, byte for byte; a refusal is a message, nothing is written
// and the plan stays as it was.
#include <doctest/doctest.h>

#include <fstream>
#include <iterator>
#include <sstream>

#include "app_fixtures.h"
#include "cli/commands.h"
#include "support/test_files.h"

using namespace platefit;

namespace {

std::string bytesOf(const std::filesystem::path& path)
{
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

} // namespace

TEST_CASE("Export template writes the kept plates' template as platefit template does from the plan")
{
    const auto folder = test::scratchDir("app_state_template");
    AppState state(test::builtinCatalog());
    const TemplatesExport noBone = exportPlanTemplates(state.planExport(), folder / "none.stl");
    CHECK_FALSE(noBone.ok());
    CHECK(noBone.problem.find("no bone") != std::string::npos);

    test::planOnPlane(state, folder); // one kept plate, and a current one that is not
    CHECK(state.defaultTemplatePath() == folder / "plane_template.stl");
    const auto viewerFile = folder / "viewer_template.stl";
    const TemplatesExport made = exportPlanTemplates(state.planExport(), viewerFile);
    REQUIRE_MESSAGE(made.ok(), made.problem);
    REQUIRE(made.templates.size() == 1);
    CHECK(made.templates[0].plates == std::vector<std::size_t>{1});
    REQUIRE(made.written == std::vector<std::filesystem::path>{viewerFile});

    const auto plan = folder / "plan.json";
    REQUIRE(state.savePlan(plan).ok());
    const auto cliFile = folder / "cli_template.stl";
    std::ostringstream out, err;
    CliStreams io{out, err};
    const std::vector<std::string> words{"template", "--plan", plan.string(), "--out", cliFile.string()};
    REQUIRE_MESSAGE(runCommand(words, io) == ExitOk, err.str());
    const std::string bytes = bytesOf(viewerFile);
    CHECK(bytes.size() > 84);
    CHECK(bytes == bytesOf(cliFile));
}

TEST_CASE("Export template refuses a plan with no kept plate, writes nothing and keeps the plan")
{
    const auto folder = test::scratchDir("app_state_template_none");
    AppState state(test::builtinCatalog());
    REQUIRE(state.openBone(test::writePlane(folder)).ok());
    REQUIRE(state.placeAt({0.0f, 0.0f, 0.0f}).ok()); // placed, not kept
    const auto before = test::planText(state, folder / "before.json");
    const TemplatesExport refused = exportPlanTemplates(state.planExport(), folder / "t.stl");
    CHECK(refused.code == ExitBadInput);
    CHECK(refused.problem.find("no kept plate") != std::string::npos);
    CHECK_FALSE(std::filesystem::exists(folder / "t.stl"));
    CHECK(test::planText(state, folder / "after.json") == before);
}
