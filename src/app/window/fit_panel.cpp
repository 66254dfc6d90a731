// The fit panel (see fit_panel.h).
#include <algorithm>
#include <string>
#include <cstdio>

#include <imgui.h>

#include "app/window/detail/fit_panel.h"
#include "app/window/detail/ui_colours.h"
#include "app/window/detail/ui_section.h"
#include "core/limits.h"
#include "core/number_text.h"

namespace platefit {
namespace {

ImVec4 opaque(const glm::vec3& rgb) { return {rgb.r, rgb.g, rgb.b, 1.0f}; }

// The fit of the shell the worker built last for this plate (the one drawn); null when none.
const Fit* builtFit(const PlateSlot& slot)
{
    return slot.built && slot.built->fit ? &*slot.built->fit : nullptr;
}

// "6" (mm), "no bone" (nothing under the hole) or "too thin" (bone, but no screw stays inside it).
std::string screwText(const RingFit& hole)
{
    if (!hole.onBone) {
        return "no bone";
    }
    if (!hole.screwMm) {
        return "too thin";
    }
    return numberText(*hole.screwMm);
}

// One column per hole (a plate has a handful): its screw, and on hover the
// bone under it and its gap.
void screwTable(const Fit& fit)
{
    constexpr ImGuiTableFlags flags = ImGuiTableFlags_Borders | ImGuiTableFlags_SizingStretchSame;
    if (fit.rings.empty() || !ImGui::BeginTable("screws", static_cast<int>(fit.rings.size()) + 1, flags)) {
        return;
    }
    ImGui::TableSetupColumn("Hole", ImGuiTableColumnFlags_WidthFixed);
    for (std::size_t i = 0; i < fit.rings.size(); ++i) {
        ImGui::TableSetupColumn(std::to_string(i + 1).c_str());
    }
    ImGui::TableHeadersRow();
    ImGui::TableNextRow();
    ImGui::TableNextColumn();
    ImGui::TextUnformatted("Screw, mm");
    for (const RingFit& hole : fit.rings) {
        ImGui::TableNextColumn();
        const std::string screw = screwText(hole);
        ImGui::PushStyleColor(ImGuiCol_Text,
                              hole.screwMm ? ImGui::GetStyleColorVec4(ImGuiCol_Text) : errorColour);
        ImGui::TextWrapped("%s", screw.c_str());
        ImGui::PopStyleColor();
        if (ImGui::IsItemHovered()) {
            if (hole.onBone) {
                ImGui::SetTooltip(hole.boneThicknessMm >= kBoneThicknessCap
                                      ? "bone %.0f mm or more, gap %.2f mm"
                                      : "bone %.1f mm, gap %.2f mm",
                                  double(hole.boneThicknessMm), double(hole.gapMm));
            } else {
                ImGui::SetTooltip("no bone under the hole");
            }
        }
    }
    ImGui::EndTable();
}

} // namespace

void drawVerdictDot(const PlateSlot& slot)
{
    const float radius = ImGui::GetTextLineHeight() * 0.3f;
    const ImVec2 at = ImGui::GetCursorScreenPos();
    const float line = ImGui::GetTextLineHeight();
    const ImVec2 centre(at.x + radius + 1.0f, at.y + line * 0.5f);
    ImDrawList* list = ImGui::GetWindowDrawList();
    if (const Fit* fit = builtFit(slot)) {
        list->AddCircleFilled(centre, radius, ImGui::GetColorU32(verdictColour(fit->verdict)));
    } else {
        list->AddCircle(centre, radius, ImGui::GetColorU32(ImGuiCol_TextDisabled)); // not measured (yet)
    }
    ImGui::Dummy(ImVec2(2.0f * radius + 2.0f, line));
    if (ImGui::IsItemHovered()) {
        const Fit* fit = builtFit(slot);
        ImGui::SetTooltip("%s", fit ? verdictName(fit->verdict) : "not measured");
    }
}

void FitPanel::centreOnGap()
{
    std::string why;
    m_bench.recordEdit(EditKind::CentreOnGap, [&] { why = m_bench.state.centreOnGap(); });
    if (why.empty()) {
        m_bench.report("the plate is centred on the widest gap under it");
    } else {
        m_bench.report(why, true);
    }
}

bool FitPanel::command(KeyCommand command)
{
    if (command != KeyCommand::CentreOnGap) {
        return false;
    }
    centreOnGap();
    return true;
}

void FitPanel::drawOffset()
{
    AppState& state = m_bench.state;
    EditHistory& history = m_bench.history;
    const auto& range = limits::kCompressionOffsetMm;
    float offset = state.current().planned.offsetMm;
    ImGui::SetNextItemWidth(ImGui::GetContentRegionAvail().x * 0.4f);
    const bool changed = ImGui::DragFloat("Offset off bone (mm)", &offset, 0.01f, float(range.min),
                                          float(range.max), "%.2f", ImGuiSliderFlags_AlwaysClamp);
    // One undo step per drag (or typed value) of the field, as the Angle field's.
    if (ImGui::IsItemActivated() || (changed && !history.open())) {
        history.begin(EditKind::Offset, state, EditHistory::Clock::now());
    }
    if (changed) {
        state.setOffset(offset); // clamps too: a typed 5 is 2
    }
    if (ImGui::IsItemDeactivated()) {
        history.end(state);
    }
    if (ImGui::IsItemHovered()) {
        ImGui::SetTooltip("compression bend: the plate's middle stands this far off the bone, its end holes "
                          "on it\n(%g to %g mm; Ctrl+click to type)",
                          range.min, range.max);
    }
}

void FitPanel::draw()
{
    const PlateSlot& current = m_bench.state.current();
    if (!current.placed) {
        return; // the section is the current plate's (and the panel below it stays where it is)
    }
    section("FIT");
    if (ImGui::Button("Centre on gap")) {
        centreOnGap();
    }
    if (ImGui::IsItemHovered()) {
        ImGui::SetTooltip("%s: slide the plate along its path until the widest gap under it\n"
                          "lies between its middle holes",
                          keyNames(KeyCommand::CentreOnGap).c_str());
    }
    const Fit* fit = builtFit(current);
    ImGui::SameLine();
    if (!fit) {
        ImGui::TextDisabled("measured once the plate is built");
    } else {
        ImGui::TextUnformatted("Verdict");
        ImGui::SameLine();
        ImGui::TextColored(verdictColour(fit->verdict), "%s", verdictName(fit->verdict));
        if (current.builtRevision != current.revision) {
            ImGui::SameLine();
            ImGui::TextDisabled("(updating)");
        }
    }
    drawOffset(); // under the verdict, whose line is the button's
    if (!fit) {
        return;
    }
    ImGui::PushTextWrapPos(0.0f);
    for (const std::string& reason : fit->reasons) {
        ImGui::Bullet();
        ImGui::TextUnformatted(reason.c_str());
    }
    ImGui::PopTextWrapPos();
    const auto bend =
        std::max_element(fit->bridges.begin(), fit->bridges.end(),
                         [](const BridgeFit& a, const BridgeFit& b) { return a.bendDeg < b.bendDeg; });
    ImGui::Text("Largest gap   %.2f mm", double(fit->maxGapMm));
    if (bend != fit->bridges.end()) {
        ImGui::Text("Largest bend  %.1f\u00b0 at bridge %td", double(bend->bendDeg),
                    bend - fit->bridges.begin() + 1);
    }
    if (!fit->spans.empty()) {
        float widest = 0.0f;
        for (const Span& span : fit->spans) {
            widest = std::max(widest, span.width());
        }
        ImGui::Text("Gaps under it %zu, the widest %.1f mm", fit->spans.size(), double(widest));
    }
    if (fit->fragments && !fit->fragments->screws.empty()) {
        std::string held;
        for (const auto& [fragment, count] : fit->fragments->screws) {
            held += (held.empty() ? "" : ", ") + std::to_string(count) + " in " + std::to_string(fragment);
        }
        ImGui::Text("Screws per fragment  %s", held.c_str());
    }
    screwTable(*fit);
}

void FitPanel::drawGapLegend(const SceneStyle& style)
{
    const glm::ivec4& rect = m_bench.view.rect();
    const float scale = 1.0f / m_bench.view.pixelScale();
    ImGui::SetNextWindowPos(ImVec2((rect.x + 8.0f) * scale, (rect.y + rect.w - 8.0f) * scale),
                            ImGuiCond_Always, ImVec2(0.0f, 1.0f));
    ImGui::SetNextWindowBgAlpha(0.75f);
    ImGui::Begin("Gap legend", nullptr,
                 ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_AlwaysAutoResize |
                     ImGuiWindowFlags_NoInputs | ImGuiWindowFlags_NoSavedSettings |
                     ImGuiWindowFlags_NoFocusOnAppearing | ImGuiWindowFlags_NoNav);
    ImDrawList* list = ImGui::GetWindowDrawList();
    const float height = ImGui::GetTextLineHeight();
    ImGui::TextUnformatted("Gap to the bone");
    const ImVec2 at = ImGui::GetCursorScreenPos();
    const float width = 120.0f;
    const ImU32 touch = ImGui::GetColorU32(opaque(style.gapTouch));
    const ImU32 far = ImGui::GetColorU32(opaque(style.gapFar));
    // The shader mixes linearly from touching to the red limit, as this gradient does.
    list->AddRectFilledMultiColor(at, ImVec2(at.x + width, at.y + height), touch, far, far, touch);
    ImGui::Dummy(ImVec2(width, height));
    ImGui::SameLine();
    ImGui::Text("0 to %g+ mm", double(m_bench.catalog->fit().fitsMaxGap));
    const auto swatch = [&](const glm::vec3& colour, bool filled, const char* label) {
        const ImVec2 p = ImGui::GetCursorScreenPos();
        const ImVec2 q(p.x + height, p.y + height);
        if (filled) {
            list->AddRectFilled(p, q, ImGui::GetColorU32(opaque(colour)));
        } else {
            list->AddRect(p, q, ImGui::GetColorU32(opaque(colour)), 0.0f, 0, 2.0f);
        }
        ImGui::Dummy(ImVec2(height, height));
        ImGui::SameLine();
        ImGui::TextUnformatted(label);
    };
    swatch(style.gapNotMeasured, true, "over a gap");
    ImGui::SameLine();
    swatch(style.span, false, "gap");
    ImGui::SameLine();
    const ImVec2 p = ImGui::GetCursorScreenPos();
    list->AddLine(ImVec2(p.x, p.y + 0.5f * height), ImVec2(p.x + height, p.y + 0.5f * height),
                  ImGui::GetColorU32(opaque(style.screw)), 3.0f);
    ImGui::Dummy(ImVec2(height, height));
    ImGui::SameLine();
    ImGui::TextUnformatted("screw");
    ImGui::End();
}

} // namespace platefit
