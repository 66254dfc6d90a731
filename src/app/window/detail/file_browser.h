// A small ImGui file browser (a modal popup): folders to walk into, the files
// the viewer can open, a path field for anything else.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace platefit {

// A checkbox the browser shows beside its file name, for a setting of what is
// opened (a RAS surface); value must outlive the open browser.
struct BrowserOption {
    const char* label = "";
    const char* tooltip = "";
    bool* value = nullptr;
};

class FileBrowser {
public:
    // Shows the browser at the folder of `start` (the working folder when empty).
    void open(const std::filesystem::path& start, std::string title, bool forSaving = false,
              std::optional<BrowserOption> option = std::nullopt);
    // Draws it while open; returns the chosen path once.
    std::optional<std::filesystem::path> draw();

private:
    struct Entry {
        std::string name;
        bool folder = false;
    };
    void list(const std::filesystem::path& folder);

    bool m_requested = false;
    bool m_forSaving = false;
    bool m_allFiles = false;
    std::optional<BrowserOption> m_option;
    std::string m_title;
    std::filesystem::path m_folder;
    std::vector<Entry> m_entries;
    std::string m_name; // the file name field
    std::string m_error;
};

} // namespace platefit
