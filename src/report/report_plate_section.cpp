// One plate's section of the report: its picture, its placement and fit, its
// bridges and its holes, all read from the plate report's JSON.
#include "planning/fit/plate_fit.h"
#include "report/detail/report_format.h"
#include "report/detail/report_page.h"

namespace platefit {

namespace {

using nlohmann::json;
using Align = Table::Align;
using Rows = std::vector<std::vector<RichText>>;

void addRow(Rows& rows, std::string label, RichText value)
{
    rows.push_back({plain(std::move(label)), std::move(value)});
}

std::string articleText(const ReportPlate& plate)
{
    std::string text = plate.planned.id;
    if (plate.spec != nullptr) {
        text += ": " + plate.spec->description + ", " + cellNumber(plate.spec->overallLength(), 0) + " mm";
    } else {
        text += " (not in the catalog)";
    }
    return text;
}

RichText verdictText(const json& fit)
{
    std::string reasons;
    for (const json& reason : fit["reasons"]) {
        reasons += (reasons.empty() ? ": " : "; ") + reason.get<std::string>();
    }
    return strong(fit["verdict"].get<std::string>()) + plain(reasons);
}

std::string spansText(const json& spans)
{
    if (spans.empty()) {
        return "none";
    }
    std::string text;
    for (const json& span : spans) {
        const double from = span["from_s"].get<double>();
        const double to = span["to_s"].get<double>();
        const auto arm = span.find("arm");
        const std::string along = arm != span.end() ? " mm along arm " + std::to_string(arm->get<int>()) +
                                                          " from the ring it leaves"
                                                    : " mm along the plate from its centre";
        text += (text.empty() ? "" : "; ") + mmText(to - from) + " wide, from " + cellNumber(from, 2) +
                " to " + cellNumber(to, 2) + along;
    }
    return text;
}

void placementRows(Rows& rows, const ReportPlate& plate)
{
    const json& report = plate.report;
    addRow(rows, "Article", plain(articleText(plate)));
    addRow(rows, "Centre", plain(pointText(report["center"]) + " (mm, LPS)"));
    addRow(rows, "Angle",
           plain(degreesText(report["angle_deg"].get<double>()) + " (direction " +
                 pointText(report["direction"]) + ")"));
    addRow(
        rows, "Baseline",
        plain(report["method"].get<std::string>() + ", every " + mmText(report["accuracy"].get<double>())));
    addRow(rows, "Kept",
           plain(plate.planned.kept ? "yes" : "no: the plate being placed when the plan was saved"));
}

// The holes on bone left and right of the line the plate crosses (fit.holes_per_side).
void sidesRow(Rows& rows, const ReportPlate& plate)
{
    // A plate that crosses no line has no such field (and [] of a const json must not look for one).
    const json& fit = plate.report["fit"];
    const auto sides = fit.find("holes_per_side");
    if (!plate.planned.across || sides == fit.end() || !sides->is_array() || sides->size() != 2) {
        return;
    }
    addRow(rows, "Holes on bone each side of fracture " + std::to_string(*plate.planned.across + 1),
           plain(std::to_string((*sides)[0].get<int>()) + " left, " + std::to_string((*sides)[1].get<int>()) +
                 " right"));
}

// The screws in each fragment the plate holds (fit.screws_per_fragment, on a bone of several).
void fragmentsRow(Rows& rows, const ReportPlate& plate)
{
    const json& fit = plate.report["fit"];
    const auto screws = fit.find("screws_per_fragment");
    if (screws == fit.end() || !screws->is_array() || screws->empty()) {
        return;
    }
    std::string text;
    for (const json& entry : *screws) {
        text += (text.empty() ? "" : ", ") + std::to_string(entry["screws"].get<int>()) + " in fragment " +
                std::to_string(entry["fragment"].get<int>());
    }
    addRow(rows, "Screws per fragment", plain(text));
}

// "bent 1.5 mm off the bone at fracture 1 (compression)", or at its middle.
void compressionRow(Rows& rows, const ReportPlate& plate)
{
    if (!(plate.planned.offsetMm > 0.0f)) {
        return;
    }
    const std::string at = plate.planned.across ? "fracture " + std::to_string(*plate.planned.across + 1)
                                                : std::string("its middle");
    addRow(rows, "Compression bend",
           plain("bent " + mmText(plate.planned.offsetMm) + " off the bone at " + at + " (compression)"));
}

void fitRows(Rows& rows, const ReportPlate& plate)
{
    const json& report = plate.report;
    const json& fit = report["fit"];
    addRow(rows, "Verdict", verdictText(fit));
    compressionRow(rows, plate);
    sidesRow(rows, plate);
    fragmentsRow(rows, plate);
    addRow(rows, "Gap, largest", plain(mmText(fit["max_gap_mm"].get<double>())));
    addRow(rows, "Gap, mean", plain(mmText(fit["mean_gap_mm"].get<double>())));
    addRow(rows, "Underside within 0.5 mm of the bone",
           plain(percentText(fit["area_within_0_5mm"].get<double>())));
    addRow(rows, "Underside within 1.5 mm of the bone",
           plain(percentText(fit["area_within_1_5mm"].get<double>())));
    addRow(rows, "Deepest into the bone", plain(mmText(fit["max_penetration_mm"].get<double>())));
    addRow(rows, "Spans (no bone under the plate)", plain(spansText(report["spans"])));
}

// The plate's own table: "Plate N" over its labels and values.
Table plateTable(const ReportPlate& plate, Rows rows)
{
    return {{{"Plate " + std::to_string(plate.number), Align::Left}, {"", Align::Left}}, std::move(rows)};
}

Table bridgeTable(const json& bridges)
{
    Table table{{{"Bridge", Align::Right},
                 {"Between holes", Align::Centre},
                 {"Bend", Align::Right},
                 {"Twist", Align::Right},
                 {"In-plane", Align::Right}},
                {}};
    for (std::size_t i = 0; i < bridges.size(); ++i) {
        const json& bridge = bridges[i];
        const auto between = bridge.find("between");
        const bool named = between != bridge.end() && between->is_array() && between->size() == 2;
        const int from = named ? (*between)[0].get<int>() : int(i) + 1;
        const int to = named ? (*between)[1].get<int>() : int(i) + 2;
        table.rows.push_back({plain(std::to_string(i + 1)),
                              plain(std::to_string(from) + "–" + std::to_string(to)),
                              plain(degreesText(bridge["bend_deg"].get<double>())),
                              plain(degreesText(bridge["twist_deg"].get<double>())),
                              plain(degreesText(bridge["inplane_deg"].get<double>()))});
    }
    return table;
}

std::string boneDepthText(double thickness)
{
    return thickness >= kBoneThicknessCap ? cellNumber(kBoneThicknessCap, 0) + " mm or more"
                                          : mmText(thickness);
}

Table holeTable(const json& rings)
{
    Table table{{{"Hole", Align::Right},
                 {"Centre (mm, LPS)", Align::Left},
                 {"Gap", Align::Right},
                 {"Bone along the screw", Align::Right},
                 {"Screw", Align::Left}},
                {}};
    for (std::size_t i = 0; i < rings.size(); ++i) {
        const json& ring = rings[i];
        const RichText number = plain(std::to_string(i + 1));
        const RichText centre = plain(pointText(ring["center"]));
        if (!ring.value("on_bone", false)) {
            table.rows.push_back({number, centre, plain("—"), plain("—"), plain("no bone")});
            continue;
        }
        const json& screw = ring["screw_mm"];
        table.rows.push_back(
            {number, centre, plain(mmText(ring["gap_mm"].get<double>())),
             plain(boneDepthText(ring["bone_thickness_mm"].get<double>())),
             plain(screw.is_null() ? std::string("none fits") : cellNumber(screw.get<double>(), 0) + " mm")});
    }
    return table;
}

ReportSection unbuiltSection(const ReportPlate& plate, std::string heading)
{
    const glm::vec3 centre = plate.planned.centre;
    Rows rows;
    addRow(rows, "Article", plain(articleText(plate)));
    addRow(rows, "Centre as planned",
           plain(pointText(json::array({centre.x, centre.y, centre.z})) + " (mm, LPS)"));
    return {std::move(heading),
            {Paragraph{strong("Not built:") +
                       plain(" " + plate.report.value("problem", std::string("unknown problem")))},
             plateTable(plate, std::move(rows))},
            true};
}

} // namespace

ReportSection plateSection(const ReportPlate& plate, const std::string& pictureLegend)
{
    const json& report = plate.report;
    const bool built = report["fit"].is_object();
    std::string heading =
        "Plate " + std::to_string(plate.number) + ": " + plate.planned.id + ", " +
        (built ? report["fit"]["verdict"].get<std::string>() : std::string("could not be built"));
    if (!built) {
        return unbuiltSection(plate, std::move(heading));
    }
    ReportSection section{std::move(heading), {}, true};
    if (plate.picture) {
        // Built in place: GCC 12 at -O2 takes a moved temporary variant for uninitialised.
        section.blocks.emplace_back(std::in_place_type<Picture>,
                                    "Plate " + std::to_string(plate.number) + ", " + plate.planned.id,
                                    *plate.picture, pictureLegend);
    }
    Rows rows;
    placementRows(rows, plate);
    fitRows(rows, plate);
    if (report.contains("warning")) {
        addRow(rows, "Note", plain(report["warning"].get<std::string>()));
    }
    section.blocks.push_back(plateTable(plate, std::move(rows)));
    section.blocks.push_back(bridgeTable(report["bridges"]));
    section.blocks.push_back(holeTable(report["rings"]));
    return section;
}

} // namespace platefit
