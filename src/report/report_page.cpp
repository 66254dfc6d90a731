// What the report says first: its head (plan, date, version), warnings, the
// bone, the fracture lines and a summary line per plate; then each plate's
// section (report_plate_section.cpp).
#include "report/detail/report_page.h"

#include "report/detail/report_format.h"

namespace platefit {

RichText plain(std::string text) { return {{std::move(text), TextSpan::Style::Plain}}; }

RichText strong(std::string text) { return {{std::move(text), TextSpan::Style::Strong}}; }

RichText code(std::string text) { return {{std::move(text), TextSpan::Style::Code}}; }

RichText operator+(RichText first, const RichText& second)
{
    first.insert(first.end(), second.begin(), second.end());
    return first;
}

namespace {

using Align = Table::Align;

// A table of labels and their values, with no header.
Table labelledRows(std::vector<std::pair<std::string, RichText>> rows)
{
    Table table{{{"", Align::Left}, {"", Align::Left}}, {}};
    for (auto& [label, value] : rows) {
        table.rows.push_back({plain(label), std::move(value)});
    }
    return table;
}

std::string readAsText(const SurfaceSource& source)
{
    if (source.iso) {
        std::string text = "CT volume, its isosurface at the bone threshold " + thresholdText(*source.iso);
        text += source.step > 1 ? ", voxel step " + std::to_string(source.step) : ", every voxel";
        text += source.allPieces ? ", every piece" : ", its largest piece";
        return text;
    }
    return source.space == SurfaceSpace::Ras ? "surface file declared RAS, mirrored in x and y into LPS"
                                             : "surface file, read as LPS";
}

RichText hashText(const ReportBone& bone)
{
    if (!bone.hashKnown) {
        return plain("not checked: the plan records no hash of it");
    }
    return bone.changed ? strong("changed since the plan was saved") + plain(" (its hash differs)")
                        : plain("as when the plan was saved (same hash)");
}

ReportSection boneSection(const ReportBone& bone)
{
    std::vector<std::pair<std::string, RichText>> rows{{"File", code(bone.source.path.string())},
                                                       {"Read as", plain(readAsText(bone.source))}};
    if (bone.source.scale != 1.0f) {
        rows.emplace_back("Scale", plain(cellNumber(bone.source.scale, 4) + " (positions multiplied by it)"));
    }
    for (const std::string& note : bone.notes) {
        rows.emplace_back("Note", plain(note));
    }
    for (const std::string& warning : bone.warnings) {
        rows.emplace_back("Warning", plain(warning));
    }
    rows.emplace_back("Surface", plain(std::to_string(bone.triangles) + " triangles"));
    rows.emplace_back("Frame", plain("LPS: +x the patient's left, +y posterior, +z superior; mm"));
    rows.emplace_back("Contents", hashText(bone));
    return {"Bone", {labelledRows(std::move(rows))}};
}

ReportSection fragmentSection(const std::vector<ReportFragment>& fragments)
{
    Table table{{{"Fragment", Align::Right},
                 {"Triangles", Align::Right},
                 {"Moved", Align::Right},
                 {"Turned", Align::Right},
                 {"Placed", Align::Left}},
                {}};
    for (const ReportFragment& fragment : fragments) {
        table.rows.push_back(
            {plain(std::to_string(fragment.number)), plain(std::to_string(fragment.triangles)),
             plain(mmText(fragment.movedMm)), plain(degreesText(fragment.turnedDeg)),
             plain(fragment.alignedRmsMm ? "aligned to the mirror, " + mmText(*fragment.alignedRmsMm) + " RMS"
                                         : std::string("by hand"))});
    }
    return {"Fragments moved",
            {Paragraph{plain("The plan puts these fragments of the bone back in place (numbered as 'platefit "
                             "fragments' numbers them; moved: their centre). Its plates are planned on the "
                             "bone with them there. A fragment aligned to the mirror image of the other side "
                             "gives its RMS distance to it.")},
             std::move(table)}};
}

RichText pointOf(const glm::vec3& p) { return plain(pointText(nlohmann::json::array({p.x, p.y, p.z}))); }

ReportSection fractureSection(const std::vector<FractureLine>& lines)
{
    Table table{{{"Line", Align::Right},
                 {"Points", Align::Right},
                 {"From (mm, LPS)", Align::Left},
                 {"To (mm, LPS)", Align::Left},
                 {"Length on the bone", Align::Right},
                 {"Note", Align::Left}},
                {}};
    for (std::size_t i = 0; i < lines.size(); ++i) {
        const FractureLine& line = lines[i];
        const RichText number = plain(std::to_string(i + 1));
        const RichText points = plain(std::to_string(line.points.size()));
        if (line.points.empty()) {
            table.rows.push_back({number, points, plain("—"), plain("—"), plain("—"), plain("")});
            continue;
        }
        std::string notes;
        for (const std::string& warning : line.warnings) {
            notes += (notes.empty() ? "" : "; ") + warning;
        }
        table.rows.push_back({number, points, pointOf(line.points.front()), pointOf(line.points.back()),
                              plain(mmText(line.length())), plain(notes)});
    }
    return {"Fracture lines",
            {Paragraph{plain("Left of a line is the left hand of someone standing on the bone and looking "
                             "along it, from its first point toward its last.")},
             std::move(table)}};
}

RichText summaryText(const ReportPlate& plate)
{
    const nlohmann::json& fit = plate.report["fit"];
    return strong(fit.is_object() ? fit["verdict"].get<std::string>() : "could not be built");
}

ReportSection summarySection(const std::vector<ReportPlate>& plates)
{
    Table table{{{"Plate", Align::Right}, {"Article", Align::Left}, {"Verdict", Align::Left}}, {}};
    for (const ReportPlate& plate : plates) {
        table.rows.push_back(
            {plain(std::to_string(plate.number)), plain(plate.planned.id), summaryText(plate)});
    }
    return {"Plates", {std::move(table)}};
}

} // namespace

ReportPage reportPage(const ReportDocument& document)
{
    ReportPage page;
    page.title = "platefit report: " + document.plan.filename().string();
    page.opening.push_back(labelledRows({{"Plan", code(document.plan.string())},
                                         {"Written", plain(document.date)},
                                         {"platefit", plain(document.version)}}));
    for (const std::string& warning : document.warnings) {
        page.opening.emplace_back(std::in_place_type<WarningNote>, warning);
    }
    page.sections.push_back(boneSection(document.bone));
    if (!document.fragments.empty()) {
        page.sections.push_back(fragmentSection(document.fragments));
    }
    if (!document.fractures.empty()) {
        page.sections.push_back(fractureSection(document.fractures));
    }
    page.sections.push_back(summarySection(document.plates));
    for (const ReportPlate& plate : document.plates) {
        page.sections.push_back(plateSection(plate, document.pictureLegend));
    }
    return page;
}

} // namespace platefit
