// The PLATE MODEL section: the catalog's plates in their groups, each with its
// picture (plate_icon.h), and Mirror at the title's end for an L plate of the
// other side. Choosing a plate keeps the current plate's centre, aim and
// offset; each choice is one undo step.
#include <algorithm>

#include <imgui.h>

#include "app/window/detail/placement_tool.h"
#include "app/window/detail/plate_groups.h"
#include "app/window/detail/plate_icon.h"
#include "app/window/detail/ui_colours.h"
#include "app/window/detail/ui_section.h"

namespace platefit {
namespace {

constexpr float nameWidth = 74.0f; // the radio button and the longest id ("L4-right", "M-4322")
constexpr float iconWidth = 96.0f; // the longest plate fills it
// The list scrolls past the height of this many straight plates' rows: a
// catalog of many plates would otherwise push the rest of the panel down or
// off the window, and the panel below keeps its place.
constexpr float listCapRows = 3.0f;

// Moves the cursor down so that an item of this height sits in the middle of the row's.
void centreInRow(float rowHeight, float itemHeight)
{
    ImGui::SetCursorPosY(ImGui::GetCursorPosY() + std::max(0.0f, 0.5f * (rowHeight - itemHeight)));
}

} // namespace

void PlacementTool::drawPlateModels()
{
    sectionTitle("PLATE MODEL");
    drawMirrorButton(); // a small button, as tall as the title: the panel below stays where it was
    ImGui::Separator();
    const std::vector<PlateGroup> groups = plateGroups(m_bench.catalog->plates());
    // Last frame's height of the list: the list is as tall as its plates, up to the cap.
    // Below the cap the list is as tall as its rows (the last one's trailing
    // spacing aside) and has nothing to scroll: the wheel over it scrolls the panel.
    const float spacing = ImGui::GetStyle().ItemSpacing.y;
    const float listCap = listCapRows * ImGui::GetFrameHeight() + (listCapRows - 1.0f) * spacing;
    const bool scrolls = m_plateListHeight > listCap;
    ImGui::BeginChild("plate list", ImVec2(0.0f, std::min(m_plateListHeight, listCap)), false,
                      scrolls ? 0 : ImGuiWindowFlags_NoScrollbar | ImGuiWindowFlags_NoScrollWithMouse);
    drawPlateList(groups);
    // Each row ends in the spacing between items (TableNextRow's height): the last row's,
    // and the table's after it, are the spacing the child gets after it.
    m_plateListHeight = std::max(ImGui::GetCursorPosY() - 2.0f * spacing, 1.0f);
    ImGui::EndChild();
}

void PlacementTool::drawPlateList(const std::vector<PlateGroup>& groups)
{
    const float frame = ImGui::GetFrameHeight();
    // A shaped plate is about as tall as it is wide: its icon gets up to two
    // rows' height, and every icon the one scale, so sizes compare across groups.
    std::vector<const PlateSpec*> all;
    for (const PlateGroup& group : groups) {
        all.insert(all.end(), group.plates.begin(), group.plates.end());
    }
    const float scale = iconScale(all, glm::vec2(iconWidth - 4.0f, 2.0f * frame));
    ImDrawList* list = ImGui::GetWindowDrawList();
    const ImU32 metal = ImGui::GetColorU32(goldColour);
    const ImU32 background = ImGui::GetColorU32(ImGuiCol_WindowBg);
    const std::string& chosenId = m_bench.state.current().planned.id;
    for (const PlateGroup& group : groups) {
        if (groups.size() > 1) { // a title over the only group would say nothing
            ImGui::TextDisabled("%s", group.title.c_str());
        }
        // No padding above or below a cell: each row ends in the spacing between
        // items instead, so straight plates are spaced as a list of items is.
        ImGui::PushStyleVar(ImGuiStyleVar_CellPadding, ImVec2(2.0f, 0.0f));
        const bool shown = ImGui::BeginTable(group.name.c_str(), 3, ImGuiTableFlags_SizingFixedFit);
        ImGui::PopStyleVar();
        if (!shown) {
            continue;
        }
        // Fixed widths: the columns of every group line up.
        ImGui::TableSetupColumn("name", ImGuiTableColumnFlags_WidthFixed, nameWidth);
        ImGui::TableSetupColumn("icon", ImGuiTableColumnFlags_WidthFixed, iconWidth);
        ImGui::TableSetupColumn("size", ImGuiTableColumnFlags_WidthStretch);
        for (const PlateSpec* plate : group.plates) {
            ImGui::PushID(plate->id.c_str());
            const float height = std::max(frame, plateExtent(*plate).size().y * scale + 2.0f);
            const glm::vec2 box(iconWidth, height);
            ImGui::TableNextRow(0, height + ImGui::GetStyle().ItemSpacing.y);
            ImGui::TableNextColumn();
            centreInRow(height, frame);
            const bool chosen = chosenId == plate->id || (plate->article && chosenId == *plate->article);
            if (ImGui::RadioButton(plate->id.c_str(), chosen)) {
                m_bench.recordEdit(EditKind::PlateModel, [&] { m_bench.state.setArticle(plate->id); });
            }
            ImGui::TableNextColumn();
            drawPlateIcon(list, ImGui::GetCursorScreenPos(), plateIconShape(*plate, box, scale), metal,
                          background);
            ImGui::Dummy(ImVec2(box.x, box.y));
            if (ImGui::IsItemHovered()) {
                ImGui::SetTooltip("%s%s%s", plate->description.c_str(), plate->article ? "\narticle " : "",
                                  plate->article ? plate->article->c_str() : "");
            }
            ImGui::TableNextColumn();
            centreInRow(height, frame);
            ImGui::AlignTextToFramePadding();
            ImGui::Text("%d holes  %.0f mm", plate->holes(), double(plate->overallLength()));
            ImGui::PopID();
        }
        ImGui::EndTable();
    }
}

void PlacementTool::drawMirrorButton()
{
    const PlateSpec* spec = m_bench.state.currentSpec();
    const PlateSpec* mirror = spec ? m_bench.catalog->mirrorOf(*spec) : nullptr;
    const char* label = "Mirror L/R";
    const float width = ImGui::CalcTextSize(label).x + 2.0f * ImGui::GetStyle().FramePadding.x;
    ImGui::SameLine(ImGui::GetContentRegionMax().x - width);
    ImGui::BeginDisabled(mirror == nullptr);
    if (ImGui::SmallButton(label)) {
        mirrorPlate();
    }
    ImGui::EndDisabled();
    if (ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled)) {
        const std::string key = keyNames(KeyCommand::MirrorPlate);
        if (mirror != nullptr) {
            ImGui::SetTooltip("%s: %s becomes %s, its centre, aim and offset kept", key.c_str(),
                              spec->id.c_str(), mirror->id.c_str());
        } else {
            ImGui::SetTooltip("%s: an L plate becomes the other side's; this plate has no mirror image",
                              key.c_str());
        }
    }
}

void PlacementTool::mirrorPlate()
{
    const std::string before = m_bench.state.current().planned.id;
    Status done = Done{};
    m_bench.recordEdit(EditKind::Mirror, [&] { done = m_bench.state.mirrorPlate(); });
    if (done) {
        m_bench.report(before + " mirrored: the plate is " + m_bench.state.current().planned.id);
    } else {
        m_bench.report(done.error() + ": nothing changed");
    }
}

} // namespace platefit
