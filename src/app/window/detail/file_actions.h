// File actions: the FILES section (open, export, save), the file browser, the
// welcome screen's Open..., Ctrl+E and Ctrl+S, and the question asked before a
// close, or opening another file, would lose a plan changed since it was saved.
// An export runs in the background (ExportWorker) on the plan as it was when
// asked for, one at a time; the plan may be edited, saved or replaced meanwhile.
// Opening itself is the viewer's (it replaces the plan under every tool): this
// asks it to, through the opener it is given.
#pragma once

#include <filesystem>
#include <functional>
#include <optional>
#include <string>

#include "app/model/plan_export.h"
#include "app/window/detail/file_browser.h"
#include "app/window/detail/key_commands.h"
#include "app/window/detail/status_line.h"
#include "app/window/detail/workbench.h"

namespace platefit {

class RecoveryTool;

// A file to open, and a CT volume's threshold when it is known.
struct OpenRequest {
    std::filesystem::path path;
    std::optional<float> iso;
};

class FileActions {
public:
    // Opens a file (asking first, when askFirst, if the plan is unsaved); a failure is its message.
    using Opener = std::function<void(const OpenRequest& request, bool askFirst)>;

    // exported is called (on the export's thread) once an export is done: the window's wake-up.
    FileActions(Workbench& bench, RecoveryTool& recovery, Opener open, std::function<void()> exported)
        : m_bench(bench), m_recovery(recovery), m_open(std::move(open)), m_exports(runExportJob, std::move(exported))
    {
    }

    // Surface files opened are in RAS (--ras, the Open dialog's checkbox).
    bool rasSurface() const { return m_rasSurface; }
    void setRasSurface(bool ras) { m_rasSurface = ras; }
    // The plan's file: opened from or last saved to.
    const std::optional<std::filesystem::path>& planFile() const { return m_planFile; }
    // A plan was opened (planFile: its file; none for a bone): the fields follow
    // it. Returns the plan's file, or the one a first save would write.
    std::filesystem::path planOpened(const std::optional<std::filesystem::path>& planFile);

    bool command(KeyCommand command);
    // The export's end, once it is done: its message in the status line.
    void collectExport();
    // How far the running export is, and what it is (none while none runs).
    std::optional<StatusLine::Shown::Task> exportTask() const;
    // Blocks until a running export is done (for --frames), then collects it.
    void finishExport();
    void drawFiles();
    void drawWelcome();
    // The browser while it is open.
    void drawBrowser();

    // The question before an unsaved plan is lost (see unsaved_prompt.cpp).
    void askBeforeQuit();
    void askBeforeOpen(const OpenRequest& request);
    bool asking() const;
    // The close was answered: the window may close.
    bool quitAnswered() const { return m_unsaved.stage == UnsavedPlan::Stage::Quitting; }
    // The question while it is asked; true once the answer is to close the window.
    bool drawUnsavedPrompt();
    // Once the file opened after "Open without saving" has opened: the old plan's
    // autosave is to go (true once).
    bool takeDiscardAutosave();

private:
    void exportPlates();
    void exportTemplates();
    // Starts an export of the plan as it is now, unless one runs.
    void startExport(ExportJob::Kind kind, const std::string& path, bool separate);
    void savePlan();
    // The file browser for Open, with the RAS surface checkbox.
    void browseToOpen();

    enum class Browse { Open, SavePlan, Export, ExportTemplate };
    // The whole of the unsaved-plan question, from the asking to what follows the answer.
    struct UnsavedPlan {
        enum class Stage { Idle, AskingToQuit, AskingToOpen, Quitting };
        Stage stage = Stage::Idle;
        OpenRequest open; // AskingToOpen: the file that waits for the answer
        bool discardAutosave =
            false; // Open without saving: the old plan's autosave goes once the other opens
    };

    Workbench& m_bench;
    RecoveryTool& m_recovery;
    Opener m_open;
    bool m_separateFiles = false;
    bool m_rasSurface = false;
    std::string m_openPath;
    std::string m_exportPath;
    std::string m_templatePath;
    std::string m_planPath;
    std::optional<std::filesystem::path> m_planFile;
    FileBrowser m_browser;
    Browse m_browseFor = Browse::Open;
    UnsavedPlan m_unsaved;
    ExportWorker m_exports;
    ExportJob::Kind m_exporting = ExportJob::Kind::Plates; // the running export's
};

} // namespace platefit
