// The report as one HTML page: nothing outside it (every src and href a data:
// URI or an anchor, no file beside it), the same content as the Markdown, a
// section and an embedded picture per plate, the print style sheet; the plan's
// names escaped, however hostile; base64 as RFC 4648 gives it; and the
// formats --out names (any other is a usage error).
#include <doctest/doctest.h>

#include "planning/pipeline/exit_codes.h"
#include "report/detail/base64.h"
#include "report/detail/report_html.h"
#include "report/html_checks.h"
#include "report/report_checks.h"
#include "support/pixel_colours.h"
#include "support/synthetic_surfaces.h"
#include "support/test_files.h"

using namespace platefit;
using test::contains;

namespace {

// Two plates on a ball of radius 100 (bone fills each picture).
std::filesystem::path twoPlatePlan(const std::filesystem::path& folder)
{
    return test::writePlan(folder, test::sphereMesh(100.0f, 6),
                           {test::plannedPlate("M-4322", {0, 0, 100}, {1, 0, 0}),
                            test::plannedPlate("M-4138", {100, 0, 0}, {0, 0, 1})});
}

std::vector<std::string> filesIn(const std::filesystem::path& folder)
{
    std::vector<std::string> names;
    for (const auto& entry : std::filesystem::directory_iterator(folder)) {
        names.push_back(entry.path().filename().string());
    }
    std::sort(names.begin(), names.end());
    return names;
}

constexpr std::string_view kPng = "data:image/png;base64,";

} // namespace

TEST_CASE("the HTML report is one page: every src and href inside it, no file beside it")
{
    const auto folder = test::scratchDir("report/html");
    const auto run = test::runReport(twoPlatePlan(folder), folder / "case.html");
    REQUIRE_MESSAGE(run.code == ExitOk, run.err);
    CHECK(contains(run.out, "(2 plates, 2 pictures)"));
    CHECK(filesIn(folder) == std::vector<std::string>{"bone.stl", "case.html", "plan.json"});
    const std::string html = test::readText(folder / "case.html");
    CHECK(html.starts_with("<!DOCTYPE html>"));
    int pictures = 0;
    for (const std::string& value : test::linkValues(html)) {
        CAPTURE(value.substr(0, 60));
        CHECK((value.starts_with("data:") || value.starts_with("#")));
        pictures += value.starts_with(kPng);
    }
    CHECK(pictures == 2);
    for (const char* outside :
         {"http:", "https:", "file:", "<link", "stylesheet", "@import", "url(", "<script"}) {
        CAPTURE(outside);
        CHECK_FALSE(contains(html, outside));
    }
    // The print style sheet: A4 pages, each plate on its own with its picture and tables.
    CHECK(contains(html, "@media print"));
    CHECK(contains(html, "@page { size: A4; margin:"));
    CHECK(contains(html, "section.plate { break-before: page; break-inside: avoid; }"));
}

TEST_CASE("the HTML report says what the Markdown says, with each plate's section and its picture")
{
    const auto folder = test::scratchDir("report/html_content");
    const auto plan = twoPlatePlan(folder);
    REQUIRE(test::runReport(plan, folder / "case.md").code == ExitOk);
    REQUIRE(test::runReport(plan, folder / "case.html").code == ExitOk);
    const std::string markdown = test::readText(folder / "case.md");
    const std::string html = test::readText(folder / "case.html");
    const std::string page = test::visibleText(html);
    for (const char* heading :
         {"platefit report: plan.json", "Bone", "Plates", "Plate 1: M-4322, fits", "Plate 2: M-4138, fits"}) {
        CAPTURE(heading);
        CHECK(contains(markdown, std::string(heading) + "\n"));
        CHECK(contains(page, std::string(heading) + "\n"));
    }
    for (int number : {1, 2}) {
        CAPTURE(number);
        const std::string section = test::htmlPlateSection(html, number);
        REQUIRE_FALSE(section.empty());
        CHECK(section.starts_with("<section class=\"plate\">"));
        // Every row of the plate's table, its bridges and its holes, cell by cell.
        const std::string text = test::visibleText(section);
        const std::string mdSection = test::plateSection(markdown, number);
        for (const std::string& first :
             {"Plate " + std::to_string(number), std::string("Bridge"), std::string("Hole")}) {
            const auto rows = test::tableRows(mdSection, first);
            CHECK(rows.size() >= 2);
            for (const auto& row : rows) {
                std::string cells;
                for (std::string cell : row) {
                    for (std::size_t at = cell.find("**"); at != std::string::npos; at = cell.find("**")) {
                        cell.erase(at, 2);
                    }
                    cells += cell;
                }
                CAPTURE(cells);
                CHECK(contains(text, cells));
            }
        }
        // Its picture: the PNG inside the page, the plate in gold at its middle.
        const std::size_t src = section.find(kPng);
        REQUIRE(src != std::string::npos);
        const std::string data =
            section.substr(src + kPng.size(), section.find('"', src) - src - kPng.size());
        const test::Png image = test::decodePng(test::fromBase64(data));
        CHECK(image.width == 800);
        CHECK(image.height == 600);
        CHECK(test::isGold(image.at(400, 300)));
        CHECK(test::isIvory(image.at(20, 20)));
        CHECK(contains(section, "<figcaption>the plate (gold) on the bone (ivory)"));
    }
}

TEST_CASE("names from the plan are escaped in the HTML: a plate or file named <script> stays text")
{
    const auto folder = test::scratchDir("report/html_hostile");
    // The bone's folder and file, the plan's file and a plate's article, each hostile.
    const auto plan =
        test::writePlan(folder, test::sphereMesh(50.0f, 5),
                        {test::plannedPlate("M-4138", {0, 0, 50}, {1, 0, 0}),
                         test::plannedPlate("<script>alert('plate')</script>", {0, 0, -50}, {1, 0, 0})},
                        "<script>alert(1)/<img src=x onerror=alert(2)>.stl", "<i>\"plan\"&.json");
    const auto run = test::runReport(plan, folder / "case.html");
    CHECK(run.code == ExitPlacementFailed); // the hostile article is in no catalog
    const std::string html = test::readText(folder / "case.html");
    CHECK_FALSE(contains(html, "<script"));
    CHECK_FALSE(contains(html, "<img src=x"));
    CHECK_FALSE(contains(html, "<i>"));
    CHECK(contains(html, "&lt;script&gt;alert(&#39;plate&#39;)&lt;/script&gt;"));
    CHECK(contains(html, "&lt;script&gt;alert(1)/&lt;img src=x onerror=alert(2)&gt;.stl"));
    CHECK(contains(html, "<title>platefit report: &lt;i&gt;&quot;plan&quot;&amp;.json</title>"));
    for (const std::string& value : test::linkValues(html)) {
        CHECK(value.starts_with(kPng));
    }
    CHECK(contains(test::visibleText(test::htmlPlateSection(html, 2)),
                   "Plate 2: <script>alert('plate')</script>, could not be built"));
    CHECK(htmlText("a<b>&\"c'") == "a&lt;b&gt;&amp;&quot;c&#39;");
}

TEST_CASE("base64 is RFC 4648's, padding and all")
{
    CHECK(base64("") == "");
    CHECK(base64("f") == "Zg==");
    CHECK(base64("fo") == "Zm8=");
    CHECK(base64("foo") == "Zm9v");
    CHECK(base64("foob") == "Zm9vYg==");
    CHECK(base64("fooba") == "Zm9vYmE=");
    CHECK(base64("foobar") == "Zm9vYmFy");
    const std::string bytes{'\0', '\xff', '\xfe', '\x80', '\x7f'};
    CHECK(base64(bytes) == "AP/+gH8=");
    CHECK(test::fromBase64(base64(bytes)) == bytes);
}

TEST_CASE("--out names the format: .md, .html, .pdf; any other is a usage error naming it")
{
    const auto folder = test::scratchDir("report/formats");
    const auto plan = test::writePlan(folder, test::sphereMesh(50.0f, 4),
                                      {test::plannedPlate("M-4138", {0, 0, 50}, {1, 0, 0})});
    for (const char* name : {"case.txt", "case"}) {
        CAPTURE(name);
        const auto run = test::runReport(plan, folder / name);
        CHECK(run.code == ExitUsage);
        CHECK(contains(run.err, "a report is .md (Markdown), .html (one page) or .pdf"));
        CHECK(contains(run.err, name));
        CHECK_FALSE(std::filesystem::exists(folder / name));
    }
    CHECK(test::runReport(plan, folder / "upper.HTML").code == ExitOk);
}
