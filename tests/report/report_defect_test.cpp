// The report of a plan one of whose plates the builder made but is not a
// physical plate (as the pipeline refuses it: a good plate with a ring moved):
// that plate's section names it with why, the others are reported whole.
#include <doctest/doctest.h>

#include "planning/pipeline/plate_pipeline.h"
#include "planning/pipeline/plate_report.h"
#include "report/detail/report_markdown.h"
#include "report/report_checks.h"
#include "support/synthetic_surfaces.h"

using namespace platefit;
using test::contains;

TEST_CASE("a plate that is not physical is named in the report with why; the others are reported")
{
    const Catalog catalog = Catalog::builtin().value();
    const auto plane = Surface::build(std::make_shared<const TriMesh>(test::planeMesh(100.0f, 1.0f))).value();
    ReportDocument document;
    document.pictureLegend = "legend";
    for (int i = 0; i < 3; ++i) {
        const PlannedPlate planned = test::plannedPlate("M-4138", {0, -20.0f + 20.0f * i, 0}, {1, 0, 0});
        PlateGeometry geometry = computePlate(*plane, catalog, planned, true);
        REQUIRE_MESSAGE(geometry.problem.empty(), geometry.problem);
        if (i == 1) {
            geometry.implant->rings[3].centre += 3.0f * geometry.implant->rings[3].direction;
            REQUIRE_FALSE(keepIfPhysical(*catalog.find("M-4138"), geometry));
        }
        document.plates.push_back({std::size_t(i + 1), planned, plateReport(planned, geometry),
                                   catalog.find("M-4138"), std::nullopt});
    }
    const std::string markdown = reportMarkdown(reportPage(document));
    const std::string failed = test::plateSection(markdown, 2);
    CHECK(contains(failed, "## Plate 2: M-4138, could not be built"));
    CHECK(contains(failed,
                   "**Not built:** M-4138 is not a physical plate (a defect of the builder, please report "
                   "it): rings 3 and 4 are 9.0 mm apart"));
    CHECK(contains(test::plateSection(markdown, 1), "## Plate 1: M-4138, fits"));
    CHECK(contains(test::plateSection(markdown, 3), "## Plate 3: M-4138, fits"));
    const auto summary = test::tableRows(markdown, "Plate");
    REQUIRE(summary.size() == 3);
    CHECK(summary[1][2] == "**could not be built**");
}
