// The FILES section, the browser and the welcome screen; export (on its
// worker) and save (see file_actions.h). A failure is a message; the plates
// stay in the viewer.
#include "app/window/detail/file_actions.h"

#include <algorithm>
#include <new>

#include <imgui.h>
#include <imgui_stdlib.h>

#include "app/model/autosave.h"
#include "app/window/detail/recovery_tool.h"
#include "app/window/detail/ui_colours.h"
#include "app/window/detail/ui_section.h"
#include "core/file_io.h"

namespace platefit {
namespace {

enum class PathAction { None, Browse, Act };

// A path field, a browse button ("...") and an optional action button on one
// row (greyed while its action cannot be taken: an export runs).
PathAction pathField(const char* id, std::string* path, const char* hint, const char* action,
                     bool actionEnabled = true)
{
    ImGui::PushID(id);
    float browse = ImGui::GetFrameHeight() * 1.4f;
    float actionWidth =
        action ? std::max(70.0f, ImGui::CalcTextSize(action).x + 2.0f * ImGui::GetStyle().FramePadding.x)
               : 0.0f;
    float spacing = ImGui::GetStyle().ItemSpacing.x;
    ImGui::SetNextItemWidth(ImGui::GetContentRegionAvail().x - browse - spacing -
                            (action ? actionWidth + spacing : 0.0f));
    ImGui::InputTextWithHint("##path", hint, path);
    if (ImGui::IsItemHovered() && !path->empty()) {
        ImGui::SetTooltip("%s", path->c_str()); // the field shows only the start of a long path
    }
    PathAction result = PathAction::None;
    ImGui::SameLine();
    if (ImGui::Button("...", ImVec2(browse, 0))) {
        result = PathAction::Browse;
    }
    if (action) {
        ImGui::SameLine();
        ImGui::BeginDisabled(!actionEnabled);
        if (ImGui::Button(action, ImVec2(actionWidth, 0))) {
            result = PathAction::Act;
        }
        ImGui::EndDisabled();
    }
    ImGui::PopID();
    return result;
}

} // namespace

std::filesystem::path FileActions::planOpened(const std::optional<std::filesystem::path>& planFile)
{
    const auto& bonePath = m_bench.state.bone().source.path;
    m_openPath = bonePath.string();
    m_exportPath = m_bench.state.defaultExportPath().string();
    m_templatePath = m_bench.state.defaultTemplatePath().string();
    const std::filesystem::path plan = planFile.value_or(defaultPlanPath(bonePath));
    m_planPath = plan.string();
    m_planFile = planFile;
    return plan;
}

bool FileActions::command(KeyCommand command)
{
    switch (command) {
    case KeyCommand::Export: exportPlates(); return true;
    case KeyCommand::SavePlan: savePlan(); return true;
    default: return false;
    }
}

void FileActions::exportPlates() { startExport(ExportJob::Kind::Plates, m_exportPath, m_separateFiles); }

void FileActions::exportTemplates() { startExport(ExportJob::Kind::Templates, m_templatePath, false); }

void FileActions::startExport(ExportJob::Kind kind, const std::string& path, bool separate)
{
    if (m_exports.outstanding()) {
        m_bench.report("an export is running: wait for it to finish", true);
        return;
    }
    try {
        m_exports.start(ExportJob{kind, m_bench.state.planExport(), ExportOptions{path, separate}});
        m_exporting = kind;
    } catch (const std::bad_alloc&) {
        m_bench.report("not enough memory to export to " + quotedPath(path), true); // the plan stays
    }
}

void FileActions::collectExport()
{
    if (std::optional<ExportReport> done = m_exports.poll()) {
        m_bench.report(done->message, done->error);
    }
}

std::optional<StatusLine::Shown::Task> FileActions::exportTask() const
{
    const std::optional<TaskProgress::Reading> progress = m_exports.progress();
    if (!progress) {
        return std::nullopt;
    }
    return StatusLine::Shown::Task{
        m_exporting == ExportJob::Kind::Plates ? "exporting plates" : "exporting the template", *progress};
}

void FileActions::finishExport()
{
    m_exports.waitIdle();
    collectExport();
}

void FileActions::savePlan()
{
    Status saved = fail("not enough memory to save " + quotedPath(m_planPath));
    try {
        saved = m_bench.state.savePlan(m_planPath);
    } catch (const std::bad_alloc&) {
        // saved keeps its message; the plates stay in the viewer.
    }
    if (Status s = saved; !s) {
        m_bench.report(s.error(), true);
    } else {
        m_bench.report("saved plan " + m_planPath);
        m_planFile = m_planPath;
        m_recovery.planSaved(*m_planFile);
    }
}

void FileActions::browseToOpen()
{
    m_browseFor = Browse::Open;
    m_browser.open(m_openPath, "Open a bone surface or plan", false,
                   BrowserOption{"RAS surface (mirror x, y)",
                                 "The surface file is in RAS (+x right, +y anterior), as older 3D Slicer\n"
                                 "exports are: it is mirrored in x and y into LPS (+x the patient's left,\n"
                                 "+y posterior). CT volumes and plans say their own orientation.",
                                 &m_rasSurface});
}

void FileActions::drawBrowser()
{
    auto chosen = m_browser.draw();
    if (!chosen) {
        return;
    }
    switch (m_browseFor) {
    case Browse::Open:
        m_openPath = chosen->string();
        m_open(OpenRequest{*chosen, std::nullopt}, true);
        break;
    case Browse::SavePlan:
        m_planPath = chosen->string();
        savePlan();
        break;
    case Browse::Export: m_exportPath = chosen->string(); break;
    case Browse::ExportTemplate:
        m_templatePath = chosen->string();
        exportTemplates();
        break;
    }
}

void FileActions::drawWelcome()
{
    const glm::ivec4& rect = m_bench.view.rect();
    float scale = 1.0f / m_bench.view.pixelScale();
    ImVec2 centre((rect.x + rect.z * 0.5f) * scale, (rect.y + rect.w * 0.5f) * scale);
    ImGui::SetNextWindowPos(centre, ImGuiCond_Always, ImVec2(0.5f, 0.5f));
    ImGui::SetNextWindowSize(ImVec2(420, 0));
    ImGui::Begin("Welcome", nullptr,
                 ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoSavedSettings);
    ImGui::TextColored(goldColour, "platefit");
    ImGui::TextWrapped("Open the patient's bone surface (STL or OBJ from CT) or a saved plan to begin.");
    ImGui::Spacing();
    if (ImGui::Button("Open...", ImVec2(-1, 0))) {
        browseToOpen();
    }
    ImGui::TextDisabled("or drop a file onto this window");
    ImGui::End();
}

void FileActions::drawFiles()
{
    section("FILES");
    ImGuiStyle& style = ImGui::GetStyle();
    float half = (ImGui::GetContentRegionAvail().x - style.ItemSpacing.x) * 0.5f;
    switch (pathField("open", &m_openPath, "bone surface, CT volume or plan", "Open")) {
    case PathAction::Browse: browseToOpen(); break;
    case PathAction::Act: m_open(OpenRequest{m_openPath, std::nullopt}, true); break;
    case PathAction::None: break;
    }
    ImGui::Checkbox("RAS surface", &m_rasSurface);
    if (ImGui::IsItemHovered()) {
        ImGui::SetTooltip("Surface files opened are in RAS (+x right, +y anterior), as older 3D Slicer\n"
                          "exports are: mirrored in x and y into LPS. Volumes and plans say their own.");
    }
    switch (pathField("export", &m_exportPath, "plates STL file", "Export", !m_exports.outstanding())) {
    case PathAction::Browse:
        m_browseFor = Browse::Export;
        m_browser.open(m_exportPath, "Export plates to", true);
        break;
    case PathAction::Act: exportPlates(); break;
    case PathAction::None: break;
    }
    ImGui::Checkbox("Separate files", &m_separateFiles);
    ImGui::SameLine();
    ImGui::TextDisabled("  %s exports", keyNames(KeyCommand::Export).c_str());
    switch (pathField("template", &m_templatePath, "bending template STL file", "Export template",
                      !m_exports.outstanding())) {
    case PathAction::Browse:
        m_browseFor = Browse::ExportTemplate;
        m_browser.open(m_templatePath, "Export the kept plates' bending template to", true);
        break;
    case PathAction::Act: exportTemplates(); break;
    case PathAction::None: break;
    }
    if (ImGui::IsItemHovered()) {
        ImGui::SetTooltip("The bone under the kept plates, with a seat for each, to bend them on by hand\n"
                          "(as platefit template with its defaults: margin 6 mm, base 3 mm).");
    }
    if (pathField("plan", &m_planPath, "plan JSON file", nullptr) == PathAction::Browse) {
        m_browseFor = Browse::SavePlan;
        m_browser.open(m_planPath, "Save the plan as", true);
    }
    if (ImGui::Button("Save plan", ImVec2(half, 0))) {
        savePlan();
    }
    ImGui::SameLine();
    if (ImGui::Button("Open plan", ImVec2(half, 0))) {
        m_open(OpenRequest{m_planPath, std::nullopt}, true);
    }
}

} // namespace platefit
