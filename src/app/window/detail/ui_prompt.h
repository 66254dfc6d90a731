// The viewer's modal questions (unsaved plan, unsaved work to restore): their
// top and width are fixed, so their buttons stay where they are whatever the
// length of the file names they show, which go on the last line, wrapped.
#pragma once

#include <imgui.h>

namespace platefit {

// Opens the modal title (once asked, it stays until closed); true while it is
// shown: then the caller draws it and calls ImGui::EndPopup.
inline bool beginPrompt(const char* title, float width)
{
    ImGui::OpenPopup(title);
    const ImVec2 display = ImGui::GetIO().DisplaySize;
    ImGui::SetNextWindowPos(ImVec2(display.x * 0.5f, display.y * 0.35f), ImGuiCond_Always,
                            ImVec2(0.5f, 0.0f));
    ImGui::SetNextWindowSize(ImVec2(width, 0.0f));
    return ImGui::BeginPopupModal(title, nullptr, ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoMove);
}

// A line in grey that wraps at the prompt's edge.
inline void promptNote(const char* text)
{
    ImGui::PushTextWrapPos(0.0f);
    ImGui::TextDisabled("%s", text);
    ImGui::PopTextWrapPos();
}

} // namespace platefit
