#pragma once

#include "util/result.h"

#include <QMainWindow>

class QAction;
class QLabel;
class QSplitter;

namespace yalta::editor {
class DiagnosticsDock;
class DiagramPane;
class EditActions;
class PaletteDock;
class PropertiesDock;
class SyncRuleTool;
class PlanDocument;
class TextView;
} // namespace yalta::editor

namespace yalta::monitor {
class ReplayMode;
class RunMode;
} // namespace yalta::monitor

namespace yalta::studio {

// The one main window of yalta-studio. It owns the PlanDocument and wires the panels to
// it: the diagram and the text view side by side in the middle, the diagnostics dock (a click sends
// the text cursor to the diagnostic's place), the File / View / Help menus and the status bar's
// error and warning counts. The work lives in the document and the panels, not here. Geometry and
// dock layout are kept in QSettings by readSettings() and on close.
class MainWindow : public QMainWindow {
    Q_OBJECT

public:
    explicit MainWindow(QWidget *parent = nullptr);
    ~MainWindow() override;

    // Loads path into the document; on failure the document is unchanged and the error
    // says why (the caller decides how to tell the user).
    Status openFile(const QString &path);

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

    // Restores geometry and dock layout. Not done by the constructor, so that screenshots
    // and tests get the default layout.
    void readSettings();

    editor::PlanDocument *document() const { return m_document; }
    editor::TextView *textView() const { return m_textView; }
    editor::DiagramPane *diagramPane() const { return m_diagramPane; }
    editor::EditActions *editActions() const { return m_editActions; }
    editor::PropertiesDock *propertiesDock() const { return m_propertiesDock; }
    editor::PaletteDock *paletteDock() const { return m_paletteDock; }
    editor::DiagnosticsDock *diagnosticsDock() const { return m_diagnosticsDock; }

protected:
    void closeEvent(QCloseEvent *event) override;

private:
    void createActions();
    void open();
    bool save();
    bool saveAs();
    // Asks what to do with unsaved edits; false when the user cancels.
    bool maybeKeepEdits();
    void about();
    void goToDiagnostic(int line, int column);
    void documentChanged();
    void writeSettings() const;
    void startRunInteractively();
    void startReplayInteractively();
    // Run or replay: the editing panels step aside while the diagram shows statuses.
    void showEditingPanels(bool shown);

    editor::PlanDocument *m_document;
    editor::TextView *m_textView;
    editor::DiagramPane *m_diagramPane;
    editor::EditActions *m_editActions;
    editor::PropertiesDock *m_propertiesDock;
    editor::PaletteDock *m_paletteDock;
    editor::SyncRuleTool *m_syncRuleTool;
    QSplitter *m_splitter;
    editor::DiagnosticsDock *m_diagnosticsDock;
    QLabel *m_countsLabel;
    QAction *m_startRunAction = nullptr;
    QAction *m_stopRunAction = nullptr;
    monitor::RunMode *m_runMode = nullptr;
    QAction *m_replayAction = nullptr;
    monitor::ReplayMode *m_replayMode = nullptr;
};

} // namespace yalta::studio
