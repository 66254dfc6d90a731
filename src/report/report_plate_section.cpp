// One plate's section of the report: its picture, its placement and fit, its
// bridges and its holes, all read from the plate report's JSON.
#include <sstream>

#include "planning/fit/plate_fit.h"
#include "report/detail/report_document.h"
#include "report/detail/report_format.h"

namespace platefit {

namespace {

using nlohmann::json;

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

std::string verdictText(const json& fit)
{
    std::string text = "**" + fit["verdict"].get<std::string>() + "**";
    const json& reasons = fit["reasons"];
    for (std::size_t i = 0; i < reasons.size(); ++i) {
        text += (i == 0 ? ": " : "; ") + reasons[i].get<std::string>();
    }
    return text;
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

void placementRows(std::ostream& out, const ReportPlate& plate)
{
    const json& report = plate.report;
    out << "| Article | " << cellText(articleText(plate)) << " |\n"
        << "| Centre | " << pointText(report["center"]) << " (mm, LPS) |\n"
        << "| Angle | " << degreesText(report["angle_deg"].get<double>()) << " (direction "
        << pointText(report["direction"]) << ") |\n"
        << "| Baseline | " << report["method"].get<std::string>() << ", every "
        << mmText(report["accuracy"].get<double>()) << " |\n"
        << "| Kept | " << (plate.planned.kept ? "yes" : "no: the plate being placed when the plan was saved")
        << " |\n";
}

// The holes on bone left and right of the line the plate crosses (fit.holes_per_side).
void sidesRow(std::ostream& out, const ReportPlate& plate)
{
    // A plate that crosses no line has no such field (and [] of a const json must not look for one).
    const json& fit = plate.report["fit"];
    const auto sides = fit.find("holes_per_side");
    if (!plate.planned.across || sides == fit.end() || !sides->is_array() || sides->size() != 2) {
        return;
    }
    out << "| Holes on bone each side of fracture " << *plate.planned.across + 1 << " | "
        << (*sides)[0].get<int>() << " left, " << (*sides)[1].get<int>() << " right |\n";
}

// "bent 1.5 mm off the bone at fracture 1 (compression)", or at its middle.
void compressionRow(std::ostream& out, const ReportPlate& plate)
{
    if (!(plate.planned.offsetMm > 0.0f)) {
        return;
    }
    const std::string at = plate.planned.across ? "fracture " + std::to_string(*plate.planned.across + 1)
                                                : std::string("its middle");
    out << "| Compression bend | bent " << mmText(plate.planned.offsetMm) << " off the bone at " << at
        << " (compression) |\n";
}

void fitRows(std::ostream& out, const ReportPlate& plate)
{
    const json& report = plate.report;
    const json& fit = report["fit"];
    out << "| Verdict | " << cellText(verdictText(fit)) << " |\n";
    compressionRow(out, plate);
    sidesRow(out, plate);
    out << "| Gap, largest | " << mmText(fit["max_gap_mm"].get<double>()) << " |\n"
        << "| Gap, mean | " << mmText(fit["mean_gap_mm"].get<double>()) << " |\n"
        << "| Underside within 0.5 mm of the bone | " << percentText(fit["area_within_0_5mm"].get<double>())
        << " |\n"
        << "| Underside within 1.5 mm of the bone | " << percentText(fit["area_within_1_5mm"].get<double>())
        << " |\n"
        << "| Deepest into the bone | " << mmText(fit["max_penetration_mm"].get<double>()) << " |\n"
        << "| Spans (no bone under the plate) | " << spansText(report["spans"]) << " |\n";
}

void bridgeTable(std::ostream& out, const json& bridges)
{
    out << "\n| Bridge | Between holes | Bend | Twist | In-plane |\n|---:|:---:|---:|---:|---:|\n";
    for (std::size_t i = 0; i < bridges.size(); ++i) {
        const json& bridge = bridges[i];
        const auto between = bridge.find("between");
        const bool named = between != bridge.end() && between->is_array() && between->size() == 2;
        out << "| " << i + 1 << " | " << (named ? (*between)[0].get<int>() : int(i) + 1) << "–"
            << (named ? (*between)[1].get<int>() : int(i) + 2) << " | "
            << degreesText(bridge["bend_deg"].get<double>()) << " | "
            << degreesText(bridge["twist_deg"].get<double>()) << " | "
            << degreesText(bridge["inplane_deg"].get<double>()) << " |\n";
    }
}

std::string boneDepthText(double thickness)
{
    return thickness >= kBoneThicknessCap ? cellNumber(kBoneThicknessCap, 0) + " mm or more"
                                          : mmText(thickness);
}

void holeTable(std::ostream& out, const json& rings)
{
    out << "\n| Hole | Centre (mm, LPS) | Gap | Bone along the screw | Screw |\n|---:|---|---:|---:|---|\n";
    for (std::size_t i = 0; i < rings.size(); ++i) {
        const json& ring = rings[i];
        out << "| " << i + 1 << " | " << pointText(ring["center"]) << " | ";
        if (!ring.value("on_bone", false)) {
            out << "— | — | no bone |\n";
            continue;
        }
        out << mmText(ring["gap_mm"].get<double>()) << " | "
            << boneDepthText(ring["bone_thickness_mm"].get<double>()) << " | ";
        const json& screw = ring["screw_mm"];
        out << (screw.is_null() ? std::string("none fits") : cellNumber(screw.get<double>(), 0) + " mm")
            << " |\n";
    }
}

} // namespace

std::string plateSection(const ReportPlate& plate, const std::string& pictureLegend)
{
    std::ostringstream out;
    const json& report = plate.report;
    const bool built = report["fit"].is_object();
    out << "## Plate " << plate.number << ": " << plate.planned.id << ", "
        << (built ? report["fit"]["verdict"].get<std::string>() : std::string("could not be built"))
        << "\n\n";
    if (!built) {
        out << "**Not built:** " << report.value("problem", std::string("unknown problem")) << "\n\n"
            << "| Plate " << plate.number << " | |\n|---|---|\n"
            << "| Article | " << cellText(articleText(plate)) << " |\n"
            << "| Centre as planned | "
            << pointText(
                   json::array({plate.planned.centre.x, plate.planned.centre.y, plate.planned.centre.z}))
            << " (mm, LPS) |\n";
        return out.str();
    }
    if (plate.picture) {
        // A link with spaces or brackets in it is only a link between < and >.
        const bool plain = plate.picture->find_first_of(" ()<>") == std::string::npos;
        out << "![Plate " << plate.number << ", " << plate.planned.id << "]("
            << (plain ? *plate.picture : "<" + *plate.picture + ">") << ")\n\n*" << pictureLegend << "*\n\n";
    }
    out << "| Plate " << plate.number << " | |\n|---|---|\n";
    placementRows(out, plate);
    fitRows(out, plate);
    if (report.contains("warning")) {
        out << "| Note | " << cellText(report["warning"].get<std::string>()) << " |\n";
    }
    bridgeTable(out, report["bridges"]);
    holeTable(out, report["rings"]);
    return out.str();
}

} // namespace platefit
