// What the Controls panel's rooms share: a titled section (a grey title over a
// rule) and a toggle button.
#pragma once

#include <imgui.h>

namespace platefit {

// The title alone: a section with a small button at the title's end draws the rule after it.
inline void sectionTitle(const char* title)
{
    ImGui::Spacing();
    ImGui::TextColored(ImVec4(0.62f, 0.66f, 0.72f, 1.0f), "%s", title);
}

inline void section(const char* title)
{
    sectionTitle(title);
    ImGui::Separator();
}

// A button drawn as pressed when active (the Pick/View toggle, the Fracture tool).
inline bool toggleButton(const char* label, bool active, ImVec2 size)
{
    if (active) {
        ImGui::PushStyleColor(ImGuiCol_Button, ImVec4(0.72f, 0.55f, 0.20f, 1.0f));
        ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(0.08f, 0.08f, 0.08f, 1.0f));
    }
    bool pressed = ImGui::Button(label, size);
    if (active) {
        ImGui::PopStyleColor(2);
    }
    return pressed;
}

} // namespace platefit
