// A titled section of the Controls panel: a grey title over a rule.
#pragma once

#include <imgui.h>

namespace platefit {

inline void section(const char* title)
{
    ImGui::Spacing();
    ImGui::TextColored(ImVec4(0.62f, 0.66f, 0.72f, 1.0f), "%s", title);
    ImGui::Separator();
}

} // namespace platefit
