// The FRAGMENTS section (see fragment_panel.h).
#include "app/window/detail/fragment_panel.h"

#include <algorithm>
#include <cstdio>
#include <new>

#include <imgui.h>

#include "app/window/detail/ui_section.h"
#include "core/limits.h"

namespace platefit {

namespace {

const FragmentPose* poseOf(const AppState& state, std::size_t index)
{
    const auto& poses = state.fragmentPoses();
    const auto pose = std::find_if(poses.begin(), poses.end(),
                                   [&](const FragmentPose& p) { return p.number == index + 1; });
    return pose == poses.end() ? nullptr : &*pose;
}

} // namespace

template <class Move> void FragmentPanel::moveBone(const Move& move)
{
    AppState& state = m_bench.state;
    const auto shown = state.bone().surface;
    try {
        m_bench.recordEdit(EditKind::Fragment, move);
    } catch (const std::bad_alloc&) {
        m_bench.report("not enough memory to move the fragment", true);
    }
    if (state.bone().surface != shown) {
        m_bench.showBoneMesh(state.bone().surface->sharedMesh());
    }
}

void FragmentPanel::draw()
{
    AppState& state = m_bench.state;
    if (!m_tool.available()) {
        return;
    }
    const std::vector<Fragment>& pieces = state.fragments();
    const std::optional<std::size_t> selected = m_tool.selected();
    section("FRAGMENTS");
    const std::size_t shownRows = std::min<std::size_t>(pieces.size(), 8);
    ImGui::BeginChild("fragments",
                      ImVec2(0, float(shownRows) * ImGui::GetTextLineHeightWithSpacing() + 4.0f));
    for (std::size_t i = 0; i < pieces.size(); ++i) {
        const FragmentPose* pose = poseOf(state, i);
        char label[128];
        if (pose) {
            const glm::dvec3 centre = pieces[i].centre;
            std::snprintf(label, sizeof label, "%zu   %zu tri   moved %.1f mm, %.1f deg", i + 1,
                          pieces[i].triangles.size(), shiftOf(pose->motion, centre),
                          rotationDegrees(pose->motion));
        } else {
            std::snprintf(label, sizeof label, "%zu   %zu triangles", i + 1, pieces[i].triangles.size());
        }
        if (ImGui::Selectable(label, selected == i)) {
            m_tool.select(selected == i ? std::nullopt : std::optional<std::size_t>(i));
        }
        if (selected == i && m_tool.dragging()) {
            ImGui::SetScrollHereY(); // the fragment clicked in the view, in sight in the list
        }
    }
    ImGui::EndChild();
    m_tool.drawToggles();
    if (!selected) {
        ImGui::TextDisabled("Pick one here, or turn on Move and click it");
        return;
    }
    const std::size_t index = *selected;
    ImGui::InputFloat3("Turn (deg)", &m_turnDeg.x, "%.1f");
    ImGui::InputFloat3("Shift (mm)", &m_shiftMm.x, "%.2f");
    for (int k = 0; k < 3; ++k) {
        m_turnDeg[k] = std::clamp(m_turnDeg[k], float(limits::kFragmentTurnDeg.min),
                                  float(limits::kFragmentTurnDeg.max));
        m_shiftMm[k] = std::clamp(m_shiftMm[k], -100.0f, 100.0f);
    }
    if (ImGui::Button("Move")) {
        const FragmentPose* pose = poseOf(state, index);
        const glm::dvec3 centre = pose ? pose->motion.apply(pieces[index].centre) : pieces[index].centre;
        const RigidMotion motion = motionFromAngles(glm::dvec3(m_turnDeg), glm::dvec3(m_shiftMm), centre);
        moveBone([&] {
            if (Status moved = state.moveFragment(index, motion); !moved) {
                m_bench.report(moved.error(), true);
            }
        });
    }
    if (ImGui::IsItemHovered()) {
        ImGui::SetTooltip("Turns the fragment about its centre (x, then y, then z), then shifts it");
    }
    ImGui::SameLine();
    if (ImGui::Button("Align to mirror")) {
        moveBone([&] {
            const auto aligned = state.alignFragmentToMirror(index);
            if (!aligned) {
                m_bench.report(aligned.error(), true);
                return;
            }
            char said[160];
            std::snprintf(said, sizeof said,
                          "fragment %zu aligned to the mirror: %.2f mm rms, moved %.1f mm, turned %.1f deg",
                          index + 1, aligned->rmsMm, aligned->motionMm, aligned->motionDeg);
            m_bench.report(said);
        });
    }
    if (ImGui::IsItemHovered()) {
        ImGui::SetTooltip("Registers the fragment onto the mirror image of the rest of the bone\n"
                          "across its mid-sagittal plane, from where it stands");
    }
    ImGui::SameLine();
    ImGui::BeginDisabled(poseOf(state, index) == nullptr);
    if (ImGui::Button("Reset")) {
        moveBone([&] {
            if (Status reset = state.resetFragment(index); !reset) {
                m_bench.report(reset.error(), true);
            }
        });
    }
    ImGui::EndDisabled();
}

} // namespace platefit
