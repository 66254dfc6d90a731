// The file browser lists one folder at a time; errors (no permission, a
// vanished folder) show inside it instead of closing it. With no file named,
// Open takes the folder itself (a DICOM series).
#include "app/window/detail/file_browser.h"

#include <algorithm>
#include <system_error>

#include <imgui.h>
#include <imgui_stdlib.h>

#include "core/file_formats.h"

namespace platefit {
namespace {

// A file platefit can open: a mesh, a volume or a plan (core/file_formats).
bool openable(const std::filesystem::path& path) { return formatOfName(path) != nullptr; }

} // namespace

void FileBrowser::open(const std::filesystem::path& start, std::string title, bool forSaving,
                       std::optional<BrowserOption> option)
{
    m_option = option;
    std::error_code ec;
    std::filesystem::path folder = start.empty() ? std::filesystem::current_path(ec) : start;
    if (!std::filesystem::is_directory(folder, ec)) {
        m_name = folder.filename().string();
        folder = folder.parent_path();
    } else {
        m_name.clear();
    }
    if (folder.empty()) {
        folder = std::filesystem::current_path(ec);
    }
    m_title = std::move(title);
    m_forSaving = forSaving;
    m_requested = true;
    list(std::filesystem::absolute(folder, ec));
}

void FileBrowser::list(const std::filesystem::path& folder)
{
    std::error_code ec;
    std::vector<Entry> entries;
    for (auto it = std::filesystem::directory_iterator(folder, ec);
         !ec && it != std::filesystem::directory_iterator(); it.increment(ec)) {
        std::string name = it->path().filename().string();
        if (name.starts_with(".")) {
            continue;
        }
        bool folderEntry = it->is_directory(ec);
        if (folderEntry || m_allFiles || openable(it->path())) {
            entries.push_back({name, folderEntry});
        }
    }
    if (ec) {
        m_error = "cannot list '" + folder.string() + "': " + ec.message();
        return;
    }
    std::sort(entries.begin(), entries.end(), [](const Entry& a, const Entry& b) {
        return a.folder != b.folder ? a.folder : a.name < b.name;
    });
    m_error.clear();
    m_folder = folder;
    m_entries = std::move(entries);
}

std::optional<std::filesystem::path> FileBrowser::draw()
{
    if (m_requested) {
        ImGui::OpenPopup(m_title.c_str());
        m_requested = false;
    }
    ImGui::SetNextWindowSize(ImVec2(560, 440), ImGuiCond_Appearing);
    if (!ImGui::BeginPopupModal(m_title.c_str(), nullptr, ImGuiWindowFlags_NoSavedSettings)) {
        return std::nullopt;
    }
    std::optional<std::filesystem::path> chosen;
    std::optional<std::filesystem::path> enter;
    if (ImGui::Button("Up") && m_folder.has_parent_path()) {
        enter = m_folder.parent_path();
    }
    ImGui::SameLine();
    ImGui::TextUnformatted(m_folder.string().c_str());
    if (!m_error.empty()) {
        ImGui::TextColored(ImVec4(1.0f, 0.4f, 0.35f, 1.0f), "%s", m_error.c_str());
    }
    float footer = ImGui::GetFrameHeightWithSpacing() * 2.0f + 4.0f;
    ImGui::BeginChild("entries", ImVec2(0, -footer), true);
    for (const Entry& entry : m_entries) {
        std::string label = entry.folder ? "[" + entry.name + "]" : entry.name;
        if (ImGui::Selectable(label.c_str(), !entry.folder && entry.name == m_name,
                              ImGuiSelectableFlags_AllowDoubleClick)) {
            if (entry.folder) {
                enter = m_folder / entry.name;
            } else {
                m_name = entry.name;
                if (ImGui::IsMouseDoubleClicked(0)) {
                    chosen = m_folder / entry.name;
                }
            }
        }
    }
    ImGui::EndChild();
    if (enter) {
        list(*enter);
        if (!m_forSaving) {
            m_name.clear(); // a file chosen in the folder left behind
        }
    }
    ImGui::SetNextItemWidth(-200.0f);
    ImGui::InputText("##name", &m_name);
    ImGui::SameLine();
    if (ImGui::Checkbox("All files", &m_allFiles)) {
        list(m_folder);
    }

    // With no file named, Open takes the folder itself: a DICOM series is a folder of slices.
    const bool folderItself = !m_forSaving && m_name.empty();
    if (ImGui::Button(m_forSaving ? "Save" : folderItself ? "Open folder" : "Open", ImVec2(100, 0))) {
        std::filesystem::path typed(m_name);
        if (folderItself) {
            chosen = m_folder;
        } else if (!m_name.empty()) {
            chosen = typed.is_absolute() ? typed : m_folder / typed;
        }
    }
    if (folderItself && ImGui::IsItemHovered()) {
        ImGui::SetTooltip("Opens this folder as a DICOM series (its slices as one CT volume)");
    }
    ImGui::SameLine();
    if (ImGui::Button("Cancel", ImVec2(100, 0)) || ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Escape))) {
        ImGui::CloseCurrentPopup();
    }
    if (m_option && m_option->value != nullptr) {
        ImGui::SameLine(0.0f, 24.0f);
        ImGui::Checkbox(m_option->label, m_option->value);
        if (ImGui::IsItemHovered()) {
            ImGui::SetTooltip("%s", m_option->tooltip);
        }
    }
    if (chosen) {
        ImGui::CloseCurrentPopup();
    }
    ImGui::EndPopup();
    return chosen;
}

} // namespace platefit
