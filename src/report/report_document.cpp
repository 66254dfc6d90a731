// The report's Markdown: its head (plan, date, version), warnings, the bone,
// the fracture lines, a summary line per plate, then each plate's section (report_plate_section.cpp).
#include "report/detail/report_document.h"

#include <sstream>

#include "report/detail/report_format.h"

namespace platefit {

namespace {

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

std::string hashText(const ReportBone& bone)
{
    if (!bone.hashKnown) {
        return "not checked: the plan records no hash of it";
    }
    return bone.changed ? "**changed since the plan was saved** (its hash differs)"
                        : "as when the plan was saved (same hash)";
}

void boneSection(std::ostream& out, const ReportBone& bone)
{
    out << "## Bone\n\n| | |\n|---|---|\n"
        << "| File | " << codeText(bone.source.path.string()) << " |\n"
        << "| Read as | " << cellText(readAsText(bone.source)) << " |\n";
    if (bone.source.scale != 1.0f) {
        out << "| Scale | " << cellNumber(bone.source.scale, 4) << " (positions multiplied by it) |\n";
    }
    for (const std::string& note : bone.notes) {
        out << "| Note | " << cellText(note) << " |\n";
    }
    for (const std::string& warning : bone.warnings) {
        out << "| Warning | " << cellText(warning) << " |\n";
    }
    out << "| Surface | " << bone.triangles << " triangles |\n"
        << "| Frame | LPS: +x the patient's left, +y posterior, +z superior; mm |\n"
        << "| Contents | " << hashText(bone) << " |\n\n";
}

std::string pointOf(const glm::vec3& p) { return pointText(nlohmann::json::array({p.x, p.y, p.z})); }

void fractureSection(std::ostream& out, const std::vector<FractureLine>& lines)
{
    if (lines.empty()) {
        return;
    }
    out << "## Fracture lines\n\nLeft of a line is the left hand of someone standing on the bone and looking "
           "along it, from its first point toward its last.\n\n"
        << "| Line | Points | From (mm, LPS) | To (mm, LPS) | Length on the bone | Note |\n"
        << "|---:|---:|---|---|---:|---|\n";
    for (std::size_t i = 0; i < lines.size(); ++i) {
        const FractureLine& line = lines[i];
        out << "| " << i + 1 << " | " << line.points.size() << " | ";
        if (line.points.empty()) {
            out << "— | — | — | |\n";
            continue;
        }
        std::string notes;
        for (const std::string& warning : line.warnings) {
            notes += (notes.empty() ? "" : "; ") + warning;
        }
        out << pointOf(line.points.front()) << " | " << pointOf(line.points.back()) << " | "
            << mmText(line.length()) << " | " << cellText(notes) << " |\n";
    }
    out << '\n';
}

std::string summaryText(const ReportPlate& plate)
{
    const nlohmann::json& fit = plate.report["fit"];
    return fit.is_object() ? "**" + fit["verdict"].get<std::string>() + "**" : "**could not be built**";
}

void summaryTable(std::ostream& out, const std::vector<ReportPlate>& plates)
{
    out << "## Plates\n\n| Plate | Article | Verdict |\n|---:|---|---|\n";
    for (const ReportPlate& plate : plates) {
        out << "| " << plate.number << " | " << cellText(plate.planned.id) << " | " << summaryText(plate)
            << " |\n";
    }
    out << '\n';
}

} // namespace

std::string reportMarkdown(const ReportDocument& document)
{
    std::ostringstream out;
    out << "# platefit report: " << cellText(document.plan.filename().string()) << "\n\n"
        << "| | |\n|---|---|\n"
        << "| Plan | " << codeText(document.plan.string()) << " |\n"
        << "| Written | " << cellText(document.date) << " |\n"
        << "| platefit | " << cellText(document.version) << " |\n\n";
    for (const std::string& warning : document.warnings) {
        out << "> **Warning:** " << cellText(warning) << "\n\n";
    }
    boneSection(out, document.bone);
    fractureSection(out, document.fractures);
    summaryTable(out, document.plates);
    for (const ReportPlate& plate : document.plates) {
        out << plateSection(plate, document.pictureLegend) << '\n';
    }
    return out.str();
}

} // namespace platefit
