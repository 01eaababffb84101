// MainWindow's menus, one builder each (createActions() calls them in menu-bar order):
// the actions the window offers and where they sit; the work they do lives in the
// documents, panels and modes they call.

#include "app/studio/main_window.h"
#include "editor/class_library_dock.h"
#include "editor/declarations_dock.h"
#include "editor/diagnostics_dock.h"
#include "editor/diagram/diagram_scene.h"
#include "editor/diagram/diagram_view.h"
#include "editor/diagram_keyboard.h"
#include "editor/diagram_pane.h"
#include "editor/edit_actions.h"
#include "editor/palette_dock.h"
#include "editor/plan_document.h"
#include "editor/properties_dock.h"
#include "editor/recent_files.h"
#include "editor/text_pane.h"
#include "editor/theme_chooser.h"
#include "simulation/simulation_dock.h"

#include <QAction>
#include <QApplication>
#include <QDockWidget>
#include <QMenuBar>
#include <QStatusBar>
#include <QUndoStack>
#include <utility>

namespace yalta::studio {

// File: new, open, recent, save, close, the diagram's exports, quit.
void MainWindow::buildFileMenu() {
    QMenu *fileMenu = menuBar()->addMenu(tr("&File"));
    QAction *newAction = fileMenu->addAction(tr("&New"), this, &MainWindow::newFile);
    newAction->setObjectName(QStringLiteral("newAction"));
    newAction->setShortcuts(QKeySequence::New);
    newAction->setStatusTip(tr("Start a new, empty plan"));
    QAction *openAction = fileMenu->addAction(tr("&Open…"), this, &MainWindow::open);
    openAction->setObjectName(QStringLiteral("openAction"));
    openAction->setShortcuts(QKeySequence::Open);
    openAction->setStatusTip(tr("Open a plan file"));
    fileMenu->addMenu(m_recentFiles->menu());
    QAction *saveAction = fileMenu->addAction(tr("&Save"), this, &MainWindow::save);
    saveAction->setObjectName(QStringLiteral("saveAction"));
    saveAction->setShortcuts(QKeySequence::Save);
    saveAction->setStatusTip(tr("Save the plan in its canonical form"));
    QAction *saveAsAction = fileMenu->addAction(tr("Save &As…"), this, &MainWindow::saveAs);
    saveAsAction->setObjectName(QStringLiteral("saveAsAction"));
    // Some platform themes bind nothing to SaveAs (DESIGN.md §4).
    QList<QKeySequence> saveAsKeys = QKeySequence::keyBindings(QKeySequence::SaveAs);
    if (saveAsKeys.isEmpty())
        saveAsKeys = {QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_S)};
    saveAsAction->setShortcuts(saveAsKeys);
    saveAsAction->setStatusTip(tr("Save the plan in another file"));
    QAction *closeAction = fileMenu->addAction(tr("&Close"), this, &MainWindow::newFile);
    closeAction->setObjectName(QStringLiteral("closeAction"));
    closeAction->setShortcuts(QKeySequence::Close);
    closeAction->setStatusTip(tr("Close the plan (a new, empty one takes its place)"));
    fileMenu->addSeparator();
    QAction *quitAction = fileMenu->addAction(tr("&Quit"), this, &QWidget::close);
    quitAction->setObjectName(QStringLiteral("quitAction"));
    // Some platform themes bind nothing to Quit (DESIGN.md §4).
    QList<QKeySequence> quitKeys = QKeySequence::keyBindings(QKeySequence::Quit);
    if (quitKeys.isEmpty())
        quitKeys = {QKeySequence(Qt::CTRL | Qt::Key_Q)};
    quitAction->setShortcuts(quitKeys);
    quitAction->setStatusTip(tr("Quit YALTA Studio"));
    m_fileMenu = fileMenu;
    m_exportAnchor = fileMenu->insertSeparator(quitAction); // the diagram's exports
}

// Edit: the document's undo and redo, the node commands, the text's Apply and Revert, moves by
// keyboard; then Insert, the palette's menu.
void MainWindow::buildEditMenu() {
    QMenu *editMenu = menuBar()->addMenu(tr("&Edit"));
    QAction *undoAction = m_document->undoStack()->createUndoAction(this, tr("&Undo"));
    undoAction->setObjectName(QStringLiteral("undoAction"));
    undoAction->setShortcuts(QKeySequence::Undo);
    undoAction->setStatusTip(tr("Undo the last edit"));
    QAction *redoAction = m_document->undoStack()->createRedoAction(this, tr("&Redo"));
    redoAction->setObjectName(QStringLiteral("redoAction"));
    redoAction->setShortcuts(QKeySequence::Redo);
    redoAction->setStatusTip(tr("Redo the last edit undone"));
    editMenu->addActions({undoAction, redoAction});
    editMenu->addSeparator();
    const QList<QAction *> nodeActions = {m_editActions->cutAction(), m_editActions->copyAction(),
                                          m_editActions->pasteAction(),
                                          m_editActions->deleteAction()};
    editMenu->addActions(nodeActions);
    m_diagramPane->addActions(nodeActions);
    editMenu->addSeparator();
    editMenu->addActions({m_textPane->applyAction(), m_textPane->revertAction()});
    m_keyboard = new editor::DiagramKeyboard(m_document, m_diagramPane->scene(),
                                             m_diagramPane->view(), this);
    editMenu->addSeparator();
    editMenu->addActions({m_keyboard->moveUpAction(), m_keyboard->moveDownAction(),
                          m_keyboard->moveBranchLeftAction(), m_keyboard->moveBranchRightAction()});
    menuBar()->addMenu(m_paletteDock->insertMenu());
    const auto tell = [this](const QString &reason) {
        statusBar()->showMessage(reason, 5000);
    };
    connect(m_paletteDock, &editor::PaletteDock::refused, this, tell);
    connect(m_editActions, &editor::EditActions::refused, this, tell);
}

// View: the docks, the diagram's view actions, the theme.
void MainWindow::buildViewMenu() {
    QMenu *viewMenu = menuBar()->addMenu(tr("&View"));
    QAction *diagnosticsAction = m_diagnosticsDock->toggleViewAction();
    // The docks' titles have no mnemonic: their menu entries get one.
    diagnosticsAction->setText(tr("&Diagnostics"));
    diagnosticsAction->setStatusTip(tr("Show or hide the diagnostics panel"));
    viewMenu->addAction(diagnosticsAction);
    QAction *propertiesAction = m_propertiesDock->toggleViewAction();
    propertiesAction->setText(tr("&Properties"));
    propertiesAction->setStatusTip(tr("Show or hide the properties panel"));
    viewMenu->addAction(propertiesAction);
    QAction *paletteAction = m_paletteDock->toggleViewAction();
    paletteAction->setText(tr("P&alette"));
    paletteAction->setStatusTip(tr("Show or hide the palette"));
    viewMenu->addAction(paletteAction);
    for (auto [dock, text] :
         {std::pair{static_cast<QDockWidget *>(m_classLibraryDock), tr("Class &Library")},
          std::pair{static_cast<QDockWidget *>(m_declarationsDock), tr("D&eclarations")}}) {
        dock->toggleViewAction()->setText(text);
        viewMenu->addAction(dock->toggleViewAction());
    }
    viewMenu->addSeparator();
    m_viewMenu = viewMenu;
    m_viewActionsAnchor = viewMenu->addSeparator();
    viewMenu->addMenu(m_themeChooser->menu());
    showViewActions(m_diagramPane->viewActions());
}

// Run: Run mode, its environment, the clock's actions while it lasts, checkpoints, the trace,
// online edits, replay.
void MainWindow::buildRunMenu() {
    QMenu *runMenu = menuBar()->addMenu(tr("&Run"));
    m_startRunAction =
        runMenu->addAction(tr("&Start Run Mode"), this, &MainWindow::startRunInteractively);
    m_startRunAction->setObjectName(QStringLiteral("startRunAction"));
    m_startRunAction->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_R));
    m_startRunAction->setStatusTip(tr("Run the plan in the embedded world and supervise it"));
    QAction *environment =
        runMenu->addAction(tr("&Environment…"), this, &MainWindow::chooseRunEnvironment);
    environment->setObjectName(QStringLiteral("runEnvironmentAction"));
    environment->setStatusTip(
        tr("Choose what Run mode runs the plan against: the simulated world, a script, or a "
           "ROS 2 robot"));
    m_stopRunAction = runMenu->addAction(tr("&Leave Run Mode"), this, &MainWindow::stopRun);
    m_stopRunAction->setObjectName(QStringLiteral("stopRunAction"));
    m_stopRunAction->setStatusTip(tr("End the run and go back to editing"));
    m_stopRunAction->setEnabled(false);
    m_clockAnchor = runMenu->addSeparator(); // Play, Pause, Step, Speed in Run mode
    m_runMenu = runMenu;
    m_saveCheckpointAction =
        runMenu->addAction(tr("Save Run &Checkpoint…"), this, &MainWindow::saveRunCheckpoint);
    m_saveCheckpointAction->setObjectName(QStringLiteral("saveCheckpointAction"));
    m_saveCheckpointAction->setStatusTip(
        tr("Save the run, its knowledge base and world, to continue it later: open the "
           "checkpoint and start Run mode with the world file saved beside it"));
    m_saveCheckpointAction->setEnabled(false);
    m_saveTraceAction = runMenu->addAction(tr("Save &Trace…"), this, &MainWindow::saveRunTrace);
    m_saveTraceAction->setObjectName(QStringLiteral("saveTraceAction"));
    m_saveTraceAction->setStatusTip(
        tr("Save the trace of this run so far (JSON Lines, as yalta run --trace writes it); "
           "Replay Trace opens it"));
    m_saveTraceAction->setEnabled(false);
    m_editRunAction = runMenu->addAction(tr("&Edit Running Plan"));
    m_editRunAction->setObjectName(QStringLiteral("editRunAction"));
    m_editRunAction->setCheckable(true);
    m_editRunAction->setStatusTip(tr("Pause the run and edit the parts of the plan that have "
                                     "not started (the rest is greyed); uncheck to cancel"));
    m_editRunAction->setEnabled(false);
    connect(m_editRunAction, &QAction::toggled, this, &MainWindow::editRunningPlan);
    m_applyRunEditAction =
        runMenu->addAction(tr("&Apply Edit to Run"), this, &MainWindow::applyRunEdit);
    m_applyRunEditAction->setObjectName(QStringLiteral("applyRunEditAction"));
    m_applyRunEditAction->setStatusTip(
        tr("Verify the edit (semantics.md §9) and have the run take it, or say why not"));
    m_applyRunEditAction->setEnabled(false);

    runMenu->addSeparator();
    m_replayAction =
        runMenu->addAction(tr("&Replay Trace..."), this, &MainWindow::startReplayInteractively);
    m_replayAction->setObjectName(QStringLiteral("replayAction"));
    m_replayAction->setStatusTip(tr("Replay a trace written by yalta run on the diagram"));
    m_stopReplayAction = runMenu->addAction(tr("Leave Re&play"), this, &MainWindow::stopReplay);
    m_stopReplayAction->setObjectName(QStringLiteral("stopReplayAction"));
    m_stopReplayAction->setStatusTip(tr("Close the replay and go back to editing"));
    m_stopReplayAction->setEnabled(false);
}

// Simulate: the Simulation view and its commands.
void MainWindow::buildSimulateMenu() {
    QMenu *simulateMenu = menuBar()->addMenu(tr("&Simulate"));
    QAction *simulationViewAction = m_simulationDock->toggleViewAction();
    simulationViewAction->setText(tr("Simulation &View"));
    simulationViewAction->setStatusTip(tr("Show or hide the Simulation view"));
    simulateMenu->addAction(simulationViewAction);
    simulateMenu->addSeparator();
    simulateMenu->addActions({m_simulationDock->runAction(), m_simulationDock->exploreAction(),
                              m_simulationDock->cancelAction()});
    for (QAction *start : {m_simulationDock->runAction(), m_simulationDock->exploreAction()})
        connect(start, &QAction::triggered, m_simulationDock, [this] {
            m_simulationDock->show();
            m_simulationDock->raise();
        });
}

// Help: about.
void MainWindow::buildHelpMenu() {
    QMenu *helpMenu = menuBar()->addMenu(tr("&Help"));
    QAction *aboutAction = helpMenu->addAction(tr("&About YALTA Studio"), this, &MainWindow::about);
    aboutAction->setObjectName(QStringLiteral("aboutAction"));
    aboutAction->setStatusTip(tr("Show the version of YALTA Studio"));
    QAction *aboutQtAction = helpMenu->addAction(tr("About &Qt"), qApp, &QApplication::aboutQt);
    aboutQtAction->setStatusTip(tr("Show the version of Qt"));
}

} // namespace yalta::studio
