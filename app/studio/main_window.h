#pragma once

#include "editor/autosave.h"
#include "util/result.h"

#include <QMainWindow>
#include <QPointer>
#include <functional>
#include <memory>

class QAction;
class QMenu;
class QLabel;
class QSplitter;

namespace yalta::editor {
class ClassBodyView;
class DiagramKeyboard;
class DiagramViewActions;
class DiagnosticBadges;
class DiagnosticsDock;
class ClassLibraryDock;
class DeclarationsDock;
class DiagramPane;
class DiagramTabs;
class EditActions;
class PaletteDock;
class PropertiesDock;
class SyncRuleTool;
class PlanDocument;
class RecentFiles;
class TextPane;
class TextView;
class ThemeChooser;
namespace diagram {
class DiagramScene;
class DiagramView;
} // namespace diagram
} // namespace yalta::editor

namespace yalta::lang {
struct Program;
} // namespace yalta::lang

namespace yalta::monitor {
class OnlineEdit;
class ReplayMode;
class RunMode;
class RunSession;
} // namespace yalta::monitor

namespace yalta::simulation {
class SimulationDock;
}

namespace yalta::studio {

// The one main window of yalta-studio. It owns the PlanDocument and wires the panels to
// it: the diagram and the text pane side by side in the middle, the diagnostics dock (a click sends
// the text cursor to the diagnostic's place and selects its node), the File / Edit / View / Run /
// Help menus, the status bar's error and warning counts, autosave and recent files. The work lives
// in the document and the panels, not here. Geometry and dock layout are kept in QSettings by
// readSettings() and on close.
class MainWindow : public QMainWindow {
    Q_OBJECT

public:
    explicit MainWindow(QWidget *parent = nullptr);
    ~MainWindow() override;

    // Loads path into the document; on failure the document is unchanged and the error
    // says why (the caller decides how to tell the user). The file goes first in the
    // recent files, and an autosave copy of it left by a crash is offered (recoverAutosave).
    Status openFile(const QString &path);
    // Offers the document's autosave copy, if one differs from it, through the recovery
    // prompt; for an untitled document at start-up. Whether it was recovered.
    bool recoverAutosave();
    // Asks whether to recover an autosave copy; by default a dialog (tests answer
    // without one).
    void setRecoveryPrompt(editor::Autosave::Prompt prompt) {
        m_recoveryPrompt = std::move(prompt);
    }

    // Closing the window (or Quit) during a live run asks first (issue 18): save a run
    // checkpoint and quit, quit, or cancel. By default a dialog; tests answer without one.
    enum class RunExitChoice { SaveCheckpointAndQuit, Quit, Cancel };
    void setRunExitPrompt(std::function<RunExitChoice()> prompt) {
        m_runExitPrompt = std::move(prompt);
    }
    // Where Run ▸ Save Run Checkpoint writes (an empty path: cancelled); by default a file
    // dialog.
    void setCheckpointPathPrompt(std::function<QString()> prompt) {
        m_checkpointPathPrompt = std::move(prompt);
    }
    // Where Run ▸ Save Trace writes (an empty path: cancelled); by default a file dialog.
    void setTracePathPrompt(std::function<QString()> prompt) {
        m_tracePathPrompt = std::move(prompt);
    }

    // Run mode (gui.md §3): runs the document's plan, which must be free of errors, in a
    // world file (empty: the embedded world) with a script (empty: none). The editing
    // panels step aside until stopRun(). The error says why the run cannot start.
    Status startRun(const std::string &world = {}, const std::string &script = {});
    void stopRun();
    monitor::RunMode *runMode() const { return m_runMode; }
    // Replays a JSON Lines trace of the document's plan on the diagram (gui.md §3); the
    // error says why the trace is refused, with its line.
    Status startReplay(const QString &tracePath);
    void stopReplay();
    monitor::ReplayMode *replayMode() const { return m_replayMode; }

    // Restores geometry, dock layout and theme. Not done by the constructor, so that
    // screenshots and tests get the default layout.
    void readSettings();

    editor::PlanDocument *document() const { return m_document; }
    editor::TextView *textView() const { return m_textView; }
    editor::TextPane *textPane() const { return m_textPane; }
    editor::Autosave *autosave() const { return m_autosave; }
    editor::RecentFiles *recentFiles() const { return m_recentFiles; }
    editor::ThemeChooser *themeChooser() const { return m_themeChooser; }
    editor::DiagnosticBadges *diagnosticBadges() const { return m_diagnosticBadges; }
    editor::DiagramPane *diagramPane() const { return m_diagramPane; }
    editor::EditActions *editActions() const { return m_editActions; }
    editor::PropertiesDock *propertiesDock() const { return m_propertiesDock; }
    editor::PaletteDock *paletteDock() const { return m_paletteDock; }
    editor::DiagnosticsDock *diagnosticsDock() const { return m_diagnosticsDock; }
    editor::DiagramTabs *diagramTabs() const { return m_diagramTabs; }
    editor::ClassLibraryDock *classLibraryDock() const { return m_classLibraryDock; }
    editor::DeclarationsDock *declarationsDock() const { return m_declarationsDock; }
    simulation::SimulationDock *simulationDock() const { return m_simulationDock; }

protected:
    void closeEvent(QCloseEvent *event) override;

private:
    void createActions();
    // One builder per menu (main_window_menus.cpp).
    void buildFileMenu();
    void buildEditMenu();
    void buildViewMenu();
    void buildRunMenu();
    void buildSimulateMenu();
    void buildHelpMenu();
    void equipClassTab(editor::ClassBodyView *tab);
    void activateDiagram(editor::diagram::DiagramScene *scene, editor::diagram::DiagramView *view);
    void showViewActions(editor::DiagramViewActions *actions);
    void newFile();
    void open();
    void openRecent(const QString &path);
    bool save();
    bool saveAs();
    // Where the file dialogs open: the current plan's folder (empty for an untitled plan).
    QString planFolder() const;
    // Asks what to do with unsaved edits; false when the user cancels.
    bool maybeKeepEdits();
    void about();
    void goToDiagnostic(int line, int column);
    void documentChanged();
    void writeSettings() const;
    void startRunInteractively();
    // Run ▸ Environment: the dialog, its choice saved in the settings.
    void chooseRunEnvironment();
    // startRun's work with the session `make` gives (the simulated world or a robot).
    Status startRunOn(const std::function<Result<std::unique_ptr<monitor::RunSession>>(
                          std::shared_ptr<lang::Program>)> &make);
    // Pauses the run and writes its checkpoint where the path prompt says; false when
    // cancelled or refused (a dialog says why).
    bool saveRunCheckpoint();
    bool saveRunTrace();
    // Whether the window may close now: a live run asks (setRunExitPrompt()).
    bool maybeLeaveRun();
    void editRunningPlan(bool on);
    void applyRunEdit();
    void startReplayInteractively();
    // Run or replay: the editing panels step aside while the diagram shows statuses.
    void showEditingPanels(bool shown);

    editor::PlanDocument *m_document;
    editor::TextPane *m_textPane;
    editor::TextView *m_textView;
    editor::DiagramPane *m_diagramPane;
    editor::EditActions *m_editActions;
    editor::PropertiesDock *m_propertiesDock;
    editor::PaletteDock *m_paletteDock;
    editor::SyncRuleTool *m_syncRuleTool;
    editor::DiagramKeyboard *m_keyboard = nullptr;
    QMenu *m_viewMenu = nullptr;
    QMenu *m_fileMenu = nullptr;
    QAction *m_viewActionsAnchor = nullptr; // the View menu's fit and zoom go before it
    QAction *m_exportAnchor = nullptr;      // File ▸ Export goes before it
    // The current tab's; a closed tab's go with it (its actions leave the menus then).
    QPointer<editor::DiagramViewActions> m_shownViewActions;
    QSplitter *m_splitter;
    editor::DiagnosticsDock *m_diagnosticsDock;
    simulation::SimulationDock *m_simulationDock;
    QLabel *m_countsLabel;
    editor::DiagnosticBadges *m_diagnosticBadges;
    editor::Autosave *m_autosave;
    editor::Autosave::Prompt m_recoveryPrompt;
    editor::RecentFiles *m_recentFiles;
    editor::ThemeChooser *m_themeChooser;
    QAction *m_startRunAction = nullptr;
    QAction *m_stopRunAction = nullptr;
    QAction *m_saveCheckpointAction = nullptr;
    QAction *m_saveTraceAction = nullptr;
    QAction *m_editRunAction = nullptr;
    QAction *m_applyRunEditAction = nullptr;
    monitor::OnlineEdit *m_onlineEdit = nullptr; // Run mode's, while it lasts
    monitor::RunMode *m_runMode = nullptr;
    editor::DiagramTabs *m_diagramTabs = nullptr;
    editor::ClassLibraryDock *m_classLibraryDock = nullptr;
    editor::DeclarationsDock *m_declarationsDock = nullptr;
    QAction *m_replayAction = nullptr;
    QAction *m_stopReplayAction = nullptr;
    QMenu *m_runMenu = nullptr;
    QAction *m_clockAnchor = nullptr; // Run mode's clock actions go before it
    std::function<RunExitChoice()> m_runExitPrompt;
    std::function<QString()> m_checkpointPathPrompt;
    std::function<QString()> m_tracePathPrompt;
    monitor::ReplayMode *m_replayMode = nullptr;
};

} // namespace yalta::studio
