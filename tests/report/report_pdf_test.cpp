// The report printed to PDF by headless Chromium, tested in that real browser
// when chromium-headless-shell is installed (skipped with a message when not):
// the PDF has a first page and one per plate, and rendered back to PNG with
// poppler's pdftoppm (skipped likewise when absent) each plate's page shows
// its picture, the plate in gold on ivory bone, where the print style sheet
// puts it, and nothing spills onto a further page. Without the printer, a PDF report is refused with how to
// get it.
#include <doctest/doctest.h>

#include <cstdlib>

#include "planning/pipeline/exit_codes.h"
#include "report/report_checks.h"
#include "support/pixel_colours.h"
#include "support/synthetic_surfaces.h"
#include "support/test_files.h"

using namespace platefit;
using test::contains;

namespace {

bool installed(const std::string& program)
{
    return std::system(("command -v " + program + " > /dev/null 2>&1").c_str()) == 0;
}

// "/Type /Page" objects, not the "/Type /Pages" tree above them.
int pageCount(const std::string& pdf)
{
    int pages = 0;
    const std::string key = "/Type /Page";
    for (std::size_t at = pdf.find(key); at != std::string::npos; at = pdf.find(key, at + 1)) {
        pages += at + key.size() >= pdf.size() || pdf[at + key.size()] != 's';
    }
    return pages;
}

constexpr int kDpi = 72;
constexpr float kPixelsPerMm = kDpi / 25.4f;

// The bone's shading: ivory, but not the white of the page.
bool isBone(glm::vec3 c) { return test::isIvory(c) && c.b < 0.97f; }

// On a plate's page (A4 at kDpi), its picture: the gold plate framed at its
// middle, bone around it, within the 110 mm wide picture the print style
// sheet puts at the left margin (15 mm), below the heading.
void checkPicturePage(const test::Png& page)
{
    CHECK(std::abs(page.width - 210.0f * kPixelsPerMm) < 3.0f);
    CHECK(std::abs(page.height - 297.0f * kPixelsPerMm) < 3.0f);
    // The mean of the gold pixels: the plate's, as the inset's few red ones hardly move it.
    int gold = 0;
    glm::vec2 sum(0.0f);
    for (int y = 0; y < page.height; ++y) {
        for (int x = 0; x < page.width; ++x) {
            if (test::isGold(page.at(x, y))) {
                ++gold;
                sum += glm::vec2(x, y);
            }
        }
    }
    REQUIRE(gold > 100);
    const glm::vec2 plate = sum / static_cast<float>(gold) / kPixelsPerMm; // mm from the page's top left
    CAPTURE(plate);
    CHECK(std::abs(plate.x - (15.0f + 110.0f / 2.0f)) < 6.0f);
    // The picture is 82.5 mm tall, under a heading of about 10 mm.
    CHECK(std::abs(plate.y - (15.0f + 10.0f + 82.5f / 2.0f)) < 10.0f);
    // Bone off the plate's middle, 10 mm diagonally each way: beside the plate, whichever way it lies.
    for (const glm::vec2 off :
         {glm::vec2(-10, -10), glm::vec2(10, -10), glm::vec2(-10, 10), glm::vec2(10, 10)}) {
        const glm::ivec2 at((plate + off) * kPixelsPerMm);
        CHECK(isBone(page.at(at.x, at.y)));
    }
}

} // namespace

TEST_CASE("the PDF report has a page per plate and holds their pictures (when chromium is installed)")
{
    if (!installed("chromium-headless-shell")) {
        MESSAGE("skipped: chromium-headless-shell is not installed");
        return;
    }
    const auto folder = test::scratchDir("report/pdf");
    const auto plan = test::writePlan(folder, test::sphereMesh(100.0f, 6),
                                      {test::plannedPlate("M-4322", {0, 0, 100}, {1, 0, 0}),
                                       test::plannedPlate("M-4138", {100, 0, 0}, {0, 0, 1})});
    const auto pdfPath = folder / "case.pdf";
    const auto run = test::runReport(plan, pdfPath);
    REQUIRE_MESSAGE(run.code == ExitOk, run.err);
    const std::string pdf = test::readText(pdfPath);
    CHECK(pdf.starts_with("%PDF-"));
    // The plan, the bone and the summary on the first page, then each plate on its own.
    CHECK(pageCount(pdf) == 3);
    if (!installed("pdftoppm")) {
        MESSAGE("skipped rendering the PDF back: pdftoppm (poppler-utils) is not installed");
        return;
    }
    const auto prefix = folder / "page";
    const std::string command =
        "pdftoppm -png -r " + std::to_string(kDpi) + " '" + pdfPath.string() + "' '" + prefix.string() + "'";
    REQUIRE(std::system(command.c_str()) == 0);
    // No picture on the first page: nothing gold.
    const test::Png first = test::readPng(folder / "page-1.png");
    bool gold = false;
    for (int y = 0; y < first.height && !gold; ++y) {
        for (int x = 0; x < first.width && !gold; ++x) {
            gold = test::isGold(first.at(x, y));
        }
    }
    CHECK_FALSE(gold);
    for (const char* page : {"page-2.png", "page-3.png"}) {
        CAPTURE(page);
        checkPicturePage(test::readPng(folder / page));
    }
}

TEST_CASE("without chromium-headless-shell a PDF report is refused, saying how to get it")
{
    const auto folder = test::scratchDir("report/no_pdf");
    const auto plan = test::writePlan(folder, test::sphereMesh(50.0f, 4),
                                      {test::plannedPlate("M-4138", {0, 0, 50}, {1, 0, 0})});
    // No folder on PATH holds the printer.
    const auto run = test::runProgram(
        "PATH=/nonexistent", {"report", "--plan", plan.string(), "--out", (folder / "case.pdf").string()});
    CHECK(run.code == ExitBadInput);
    CHECK(contains(run.err,
                   "PDF needs chromium-headless-shell: apt install chromium-headless-shell, or write .html"));
    CHECK_FALSE(std::filesystem::exists(folder / "case.pdf"));
}
