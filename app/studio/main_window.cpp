#include "app/studio/main_window.h"

#include "editor/class_body_view.h"
#include "editor/class_library_dock.h"
#include "editor/commands/term_scope.h"
#include "editor/declarations_dock.h"
#include "editor/diagnostic_badges.h"
#include "editor/diagnostic_node.h"
#include "editor/diagnostics_dock.h"
#include "editor/diagram/diagram_scene.h"
#include "editor/diagram/diagram_view.h"
#include "editor/diagram_keyboard.h"
#include "editor/diagram_pane.h"
#include "editor/diagram_tabs.h"
#include "editor/diagram_view_actions.h"
#include "editor/drop_controller.h"
#include "editor/edit_actions.h"
#include "editor/palette_dock.h"
#include "editor/plan_document.h"
#include "editor/properties_dock.h"
#include "editor/recent_files.h"
#include "editor/sync_rule_tool.h"
#include "editor/text_pane.h"
#include "editor/text_view.h"
#include "editor/theme_chooser.h"
#include "monitor/online_edit.h"
#include "monitor/replay_mode.h"
#include "monitor/replay_session.h"
#include "monitor/robot_indicator.h"
#include "monitor/run_environment.h"
#include "monitor/run_environment_dialog.h"
#include "monitor/run_mode.h"
#include "monitor/run_session.h"
#include "monitor/run_tool_bar.h"
#include "robot/robot_link.h"
#include "simulation/simulation_dock.h"

#include <QAction>
#include <QApplication>
#include <QCloseEvent>
#include <QDockWidget>
#include <QFileDialog>
#include <QFileInfo>
#include <QLabel>
#include <QMenuBar>
#include <QMessageBox>
#include <QPushButton>
#include <QScreen>
#include <QSettings>
#include <QSplitter>
#include <QStatusBar>
#include <QUndoStack>

namespace yalta::studio {

namespace {

constexpr int kStateVersion = 1; // bump when the docks change incompatibly

const QString kOrganization = QStringLiteral("YALTA");
const QString kApplication = QStringLiteral("YALTA Studio");

QSettings studioSettings() {
    return QSettings(kOrganization, kApplication);
}

// Why a plan with errors does not run: with its first error, as `yalta check` gives it.
std::string planErrors(const editor::PlanDocument &document, const std::string &doing) {
    std::string why = "the plan has errors: fix them before " + doing;
    if (const std::string first = document.firstError(); !first.empty())
        why += " (" + first + ")";
    return why;
}

} // namespace

MainWindow::MainWindow(QWidget *parent)
    : QMainWindow(parent)
    , m_document(new editor::PlanDocument(this))
    , m_textPane(new editor::TextPane(m_document, this))
    , m_textView(m_textPane->view())
    , m_diagramPane(new editor::DiagramPane(m_document, this))
    , m_editActions(new editor::EditActions(m_document, m_diagramPane->scene(), this))
    , m_propertiesDock(new editor::PropertiesDock(m_document, m_diagramPane->scene(), this))
    , m_paletteDock(new editor::PaletteDock(m_document, m_diagramPane->scene(), this))
    , m_syncRuleTool(
          new editor::SyncRuleTool(m_document, m_diagramPane->scene(), m_diagramPane->view(), this))
    , m_splitter(new QSplitter(Qt::Horizontal, this))
    , m_diagnosticsDock(new editor::DiagnosticsDock(m_document, this))
    , m_simulationDock(new simulation::SimulationDock(m_document, m_diagramPane->scene(), this))
    , m_countsLabel(new QLabel(this))
    // After the diagram pane: its badges go on the items the pane has just laid out.
    , m_diagnosticBadges(new editor::DiagnosticBadges(m_document, m_diagramPane->scene(), this))
    , m_autosave(new editor::Autosave(m_document, this))
    , m_recentFiles(new editor::RecentFiles(kOrganization, kApplication, this))
    , m_themeChooser(new editor::ThemeChooser(kOrganization, kApplication, this)) {
    setObjectName(QStringLiteral("mainWindow"));
    m_splitter->setObjectName(QStringLiteral("centralSplitter"));
    m_diagramTabs = new editor::DiagramTabs(m_document, m_diagramPane, this);
    m_splitter->addWidget(m_diagramTabs);
    m_splitter->addWidget(m_textPane);
    // The text view gets its size hint, sixty columns (issue 18: on a 1280x720 screen it
    // had forty); the diagram gets the rest of the room, and what a wider window adds.
    m_splitter->setStretchFactor(0, 1);
    m_splitter->setStretchFactor(1, 0);
    setCentralWidget(m_splitter);
    addDockWidget(Qt::BottomDockWidgetArea, m_diagnosticsDock);
    // Beside the diagnostics, a tab: it comes forward when a simulation starts.
    tabifyDockWidget(m_diagnosticsDock, m_simulationDock);
    m_diagnosticsDock->raise();
    addDockWidget(Qt::LeftDockWidgetArea, m_paletteDock);
    m_paletteDock->acceptDropsOn(m_diagramPane->view());
    addDockWidget(Qt::RightDockWidgetArea, m_propertiesDock);
    m_classLibraryDock = new editor::ClassLibraryDock(m_document, this);
    m_declarationsDock = new editor::DeclarationsDock(m_document, this);
    addDockWidget(Qt::LeftDockWidgetArea, m_classLibraryDock);
    // Beside the diagnostics: the right column keeps its width for the properties.
    tabifyDockWidget(m_diagnosticsDock, m_declarationsDock);
    m_diagnosticsDock->raise();
    connect(m_classLibraryDock, &editor::ClassLibraryDock::bodyRequested, m_diagramTabs,
            &editor::DiagramTabs::openClass);
    connect(m_diagramTabs, &editor::DiagramTabs::classTabOpened, this, &MainWindow::equipClassTab);
    connect(m_diagramTabs, &editor::DiagramTabs::currentDiagramChanged, this,
            &MainWindow::activateDiagram);
    m_countsLabel->setObjectName(QStringLiteral("countsLabel"));
    m_countsLabel->setToolTip(tr("Errors and warnings in the plan"));
    statusBar()->addPermanentWidget(m_countsLabel);
    createActions();
    resize(1280, 800);
    resizeDocks({m_diagnosticsDock}, {150}, Qt::Vertical); // the text keeps most of the room
    // The left column wide enough for the class library's fields and their text.
    resizeDocks({m_paletteDock, m_propertiesDock}, {210, 240}, Qt::Horizontal);

    connect(m_document, &editor::PlanDocument::changed, this, &MainWindow::documentChanged);
    // Undoing back to the loaded state changes the document and its modified state.
    connect(m_document->undoStack(), &QUndoStack::cleanChanged, this, &MainWindow::documentChanged);
    connect(m_diagnosticsDock, &editor::DiagnosticsDock::diagnosticActivated, this,
            &MainWindow::goToDiagnostic);
    connect(m_recentFiles, &editor::RecentFiles::openRequested, this, &MainWindow::openRecent);
    connect(m_autosave, &editor::Autosave::failed, this, [this](const QString &error) {
        statusBar()->showMessage(tr("Autosave failed: %1").arg(error), 10000);
    });
    m_recoveryPrompt = [this](const QString &name) {
        return QMessageBox::question(
                   this, tr("Recover unsaved edits"),
                   tr("YALTA Studio stopped before the edits of %1 were saved; a copy of them "
                      "was kept. Recover them? (No drops the copy.)")
                       .arg(name),
                   QMessageBox::Yes | QMessageBox::No, QMessageBox::Yes)
               == QMessageBox::Yes;
    };
    m_runExitPrompt = [this] {
        QMessageBox box(QMessageBox::Warning, tr("Quit during a run"),
                        tr("The run is not finished. Save a checkpoint of it to continue it "
                           "later?"),
                        QMessageBox::NoButton, this);
        QPushButton *save = box.addButton(tr("&Save Checkpoint and Quit"), QMessageBox::AcceptRole);
        QPushButton *quit = box.addButton(tr("&Quit"), QMessageBox::DestructiveRole);
        box.addButton(QMessageBox::Cancel);
        box.setDefaultButton(save);
        box.exec();
        return box.clickedButton() == save   ? RunExitChoice::SaveCheckpointAndQuit
               : box.clickedButton() == quit ? RunExitChoice::Quit
                                             : RunExitChoice::Cancel;
    };
    m_checkpointPathPrompt = [this] {
        return QFileDialog::getSaveFileName(this, tr("Save run checkpoint"), planFolder(),
                                            tr("YALTA plans (*.yalta);;All files (*)"));
    };
    m_tracePathPrompt = [this] {
        return QFileDialog::getSaveFileName(this, tr("Save trace"), planFolder(),
                                            tr("Traces (*.jsonl);;All files (*)"));
    };
    m_document->clear();
    documentChanged();
}

MainWindow::~MainWindow() {
    // Run mode's panels and overlay use the diagram, which dies with the children.
    delete m_runMode;
    delete m_replayMode;
    // The document dies with the window's children, after this class's part: its undo
    // stack's last signals must not reach documentChanged() then, nor the tabs' last
    // change of current tab the panels that died before them.
    m_document->undoStack()->disconnect(this);
    m_diagramTabs->disconnect(this);
}

// A class body's tab gets what the plan's diagram has: drops from the palette and moves,
// sync rules drawn with the mouse, and the clipboard actions' shortcuts.
void MainWindow::equipClassTab(editor::ClassBodyView *tab) {
    m_paletteDock->acceptDropsOn(tab->view(), tab->scene());
    new editor::SyncRuleTool(m_document, tab->scene(), tab->view(), tab);
    tab->addActions({m_editActions->cutAction(), m_editActions->copyAction(),
                     m_editActions->pasteAction(), m_editActions->deleteAction()});
}

// The panels and actions that follow the selection act on the current tab's diagram.
void MainWindow::activateDiagram(editor::diagram::DiagramScene *scene,
                                 editor::diagram::DiagramView *view) {
    m_editActions->setScene(scene);
    m_propertiesDock->setScene(scene);
    m_paletteDock->setScene(scene);
    m_keyboard->setDiagram(scene, view);
    auto *tab = qobject_cast<editor::ClassBodyView *>(m_diagramTabs->currentWidget());
    showViewActions(tab ? tab->viewActions() : m_diagramPane->viewActions());
}

// The View menu's fit and zoom, and File ▸ Export, are the current tab's.
void MainWindow::showViewActions(editor::DiagramViewActions *actions) {
    if (m_shownViewActions) {
        for (QAction *old : {m_shownViewActions->fitAction(), m_shownViewActions->zoomInAction(),
                             m_shownViewActions->zoomOutAction()})
            m_viewMenu->removeAction(old);
        m_fileMenu->removeAction(m_shownViewActions->exportAction());
    }
    m_shownViewActions = actions;
    m_viewMenu->insertActions(m_viewActionsAnchor, {actions->fitAction(), actions->zoomInAction(),
                                                    actions->zoomOutAction()});
    m_fileMenu->insertAction(m_exportAnchor, actions->exportAction());
}

Status MainWindow::openFile(const QString &path) {
    const Status loaded = m_document->load(path);
    if (loaded.ok()) {
        m_recentFiles->add(path);
        recoverAutosave();
    }
    return loaded;
}

bool MainWindow::recoverAutosave() {
    return m_autosave->offerRecovery(m_recoveryPrompt);
}

void MainWindow::readSettings() {
    QSettings settings = studioSettings();
    const QByteArray geometry = settings.value(QStringLiteral("mainWindow/geometry")).toByteArray();
    if (geometry.isEmpty()) {
        // The first start: the default size, within the screen (issue 18: a 1280x720
        // screen had the bottom of a 1280x800 window out of sight), less a title bar.
        if (const QScreen *shown = screen())
            resize(size().boundedTo(shown->availableGeometry().size() - QSize(0, 32)));
    }
    restoreGeometry(geometry);
    restoreState(settings.value(QStringLiteral("mainWindow/state")).toByteArray(), kStateVersion);
    m_splitter->restoreState(settings.value(QStringLiteral("mainWindow/splitter")).toByteArray());
    m_themeChooser->restore();
}

void MainWindow::closeEvent(QCloseEvent *event) {
    if (!maybeLeaveRun() || !maybeKeepEdits()) {
        event->ignore();
        return;
    }
    m_autosave->discard(); // a clean close: nothing to recover
    writeSettings();
    event->accept();
}

void MainWindow::createActions() {
    buildFileMenu();
    buildEditMenu();
    buildViewMenu();
    buildRunMenu();
    buildSimulateMenu();
    buildHelpMenu();
}

void MainWindow::newFile() {
    if (!maybeKeepEdits())
        return;
    m_autosave->discard();
    m_document->clear();
}

void MainWindow::openRecent(const QString &path) {
    if (!QFileInfo::exists(path)) {
        m_recentFiles->remove(path);
        statusBar()->showMessage(
            tr("%1 no longer exists: it was removed from the recent files").arg(path), 10000);
        return;
    }
    if (!maybeKeepEdits())
        return;
    m_autosave->discard();
    const Status opened = openFile(path);
    if (!opened.ok())
        QMessageBox::warning(this, tr("Open plan"), QString::fromStdString(opened.error()));
}

void MainWindow::open() {
    const QString path = QFileDialog::getOpenFileName(this, tr("Open plan"), planFolder(),
                                                      tr("YALTA plans (*.yalta);;All files (*)"));
    if (path.isEmpty() || !maybeKeepEdits())
        return;
    m_autosave->discard();
    const Status opened = openFile(path);
    if (!opened.ok())
        QMessageBox::warning(this, tr("Open plan"), QString::fromStdString(opened.error()));
}

bool MainWindow::save() {
    if (m_document->filePath().isEmpty())
        return saveAs();
    const Status saved = m_document->save();
    if (!saved.ok())
        QMessageBox::warning(this, tr("Save plan"), QString::fromStdString(saved.error()));
    return saved.ok();
}

bool MainWindow::saveAs() {
    // In the plan's folder, its name proposed (an untitled plan: the current folder).
    QString path = QFileDialog::getSaveFileName(this, tr("Save plan"), m_document->filePath(),
                                                tr("YALTA plans (*.yalta);;All files (*)"));
    if (path.isEmpty())
        return false;
    if (QFileInfo(path).suffix().isEmpty())
        path += QStringLiteral(".yalta"); // a name without extension is a plan's
    const Status saved = m_document->save(path);
    if (!saved.ok())
        QMessageBox::warning(this, tr("Save plan"), QString::fromStdString(saved.error()));
    else
        m_recentFiles->add(path);
    return saved.ok();
}

QString MainWindow::planFolder() const {
    return m_document->filePath().isEmpty() ? QString()
                                            : QFileInfo(m_document->filePath()).absolutePath();
}

bool MainWindow::maybeKeepEdits() {
    if (!m_document->isModified())
        return true;
    const QMessageBox::StandardButton answer = QMessageBox::warning(
        this, tr("Unsaved edits"),
        tr("%1 has edits that are not saved.").arg(m_document->displayName()),
        QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel, QMessageBox::Save);
    if (answer == QMessageBox::Save)
        return save();
    return answer == QMessageBox::Discard;
}

void MainWindow::about() {
    QMessageBox::about(this, tr("About YALTA Studio"),
                       tr("<p><b>YALTA Studio %1</b></p>"
                          "<p>Editor and monitor for YALTA robot task plans.</p>")
                           .arg(QStringLiteral(YALTA_VERSION)));
}

Status MainWindow::startRun(const std::string &world, const std::string &script) {
    return startRunOn([&](std::shared_ptr<lang::Program> program) {
        return monitor::RunSession::create(std::move(program), world, script);
    });
}

Status MainWindow::startRunOn(const std::function<Result<std::unique_ptr<monitor::RunSession>>(
                                  std::shared_ptr<lang::Program>)> &make) {
    if (m_runMode)
        return Status::failure("a run is already going on");
    if (!m_document->syntaxOk() || m_document->errorCount() > 0)
        return Status::failure(planErrors(*m_document, "running it"));
    Result<std::unique_ptr<monitor::RunSession>> session =
        make(std::make_shared<lang::Program>(m_document->program()));
    if (!session.ok())
        return Status::failure(session.error());
    m_runMode = new monitor::RunMode(std::move(session).value(), this, m_diagramPane->scene(),
                                     m_diagramPane->view());
    m_onlineEdit = new monitor::OnlineEdit(m_runMode->session(), m_document, m_diagramPane->scene(),
                                           m_runMode->statusOverlay(), m_runMode);
    connect(m_onlineEdit, &monitor::OnlineEdit::activeChanged, this, [this](bool active) {
        m_editRunAction->setChecked(active);
        m_applyRunEditAction->setEnabled(active);
        showEditingPanels(active);
    });
    m_diagramTabs->setCurrentIndex(0);
    showEditingPanels(false);
    m_startRunAction->setEnabled(false);
    // The clock's actions, with their shortcuts, in the Run menu while Run mode lasts.
    monitor::RunToolBar *clock = m_runMode->toolBar();
    m_runMenu->insertActions(m_clockAnchor,
                             {clock->playAction(), clock->pauseAction(), clock->stepAction()});
    m_runMenu->insertMenu(m_clockAnchor, clock->speedMenu());
    if (robot::RobotLink *link = m_runMode->session()->robotLink())
        clock->addWidget(new monitor::RobotIndicator(*link, clock));
    for (QAction *action :
         {m_stopRunAction, m_saveCheckpointAction, m_saveTraceAction, m_editRunAction})
        action->setEnabled(true);
    return succeeded();
}

void MainWindow::stopRun() {
    delete m_runMode; // and its OnlineEdit
    m_runMode = nullptr;
    m_onlineEdit = nullptr;
    showEditingPanels(true);
    m_startRunAction->setEnabled(true);
    for (QAction *action : {m_stopRunAction, m_saveCheckpointAction, m_saveTraceAction,
                            m_editRunAction, m_applyRunEditAction})
        action->setEnabled(false);
    m_editRunAction->setChecked(false);
}

void MainWindow::editRunningPlan(bool on) {
    if (!m_onlineEdit || on == m_onlineEdit->active())
        return;
    if (on)
        m_onlineEdit->begin();
    else
        m_onlineEdit->cancel();
}

void MainWindow::applyRunEdit() {
    if (!m_onlineEdit)
        return;
    const Result<std::string> applied = m_onlineEdit->apply();
    if (applied.ok())
        statusBar()->showMessage(
            tr("Edit applied to the run: %1").arg(QString::fromStdString(applied.value())), 5000);
    else
        QMessageBox::warning(this, tr("Apply edit to the run"),
                             QString::fromStdString(applied.error()));
}

bool MainWindow::saveRunCheckpoint() {
    if (!m_runMode)
        return false;
    m_runMode->session()->clock().pause(); // a checkpoint is taken between reactions
    const QString path = m_checkpointPathPrompt();
    if (path.isEmpty())
        return false;
    const Status saved = m_runMode->session()->saveCheckpoint(path.toStdString());
    if (!saved.ok())
        QMessageBox::warning(this, tr("Save run checkpoint"),
                             QString::fromStdString(saved.error()));
    else
        statusBar()->showMessage(tr("Run saved to %1 and its world beside it").arg(path), 5000);
    return saved.ok();
}

bool MainWindow::saveRunTrace() {
    if (!m_runMode)
        return false;
    QString path = m_tracePathPrompt();
    if (path.isEmpty())
        return false;
    if (QFileInfo(path).suffix().isEmpty())
        path += QStringLiteral(".jsonl");
    const Status saved = m_runMode->session()->saveTrace(path.toStdString());
    if (!saved.ok())
        QMessageBox::warning(this, tr("Save trace"), QString::fromStdString(saved.error()));
    else
        statusBar()->showMessage(tr("Trace saved to %1").arg(path), 5000);
    return saved.ok();
}

bool MainWindow::maybeLeaveRun() {
    if (!m_runMode || m_runMode->session()->completed())
        return true;
    monitor::RunSession *session = m_runMode->session();
    const bool playing = session->clock().playing();
    session->clock().pause();
    const RunExitChoice choice = m_runExitPrompt();
    if (choice == RunExitChoice::Quit
        || (choice == RunExitChoice::SaveCheckpointAndQuit && saveRunCheckpoint()))
        return true;
    if (playing)
        session->clock().play(); // cancelled: the run goes on as it was
    return false;
}

void MainWindow::chooseRunEnvironment() {
    monitor::RunEnvironmentDialog dialog(monitor::RunEnvironment::load(kOrganization, kApplication),
                                         this);
    if (dialog.exec() == QDialog::Accepted)
        dialog.environment().save(kOrganization, kApplication);
}

void MainWindow::startRunInteractively() {
    // The environment Run ▸ Environment chose, remembered across sessions.
    const monitor::RunEnvironment e = monitor::RunEnvironment::load(kOrganization, kApplication);
    const std::string world = e.worldFile.toStdString();
    const Status started = e.kind == monitor::RunEnvironment::Kind::Robot
                               ? startRunOn([&](std::shared_ptr<lang::Program> program) {
                                     return monitor::RunSession::createOnRobot(
                                         std::move(program), world, e.robotUrl.toStdString(),
                                         e.bridgeFile.toStdString());
                                 })
                               : startRun(world, e.kind == monitor::RunEnvironment::Kind::Script
                                                     ? e.scriptFile.toStdString()
                                                     : std::string());
    if (!started.ok())
        QMessageBox::warning(this, tr("Run"), QString::fromStdString(started.error()));
}

Status MainWindow::startReplay(const QString &tracePath) {
    if (m_runMode || m_replayMode)
        return Status::failure("a run or a replay is already going on");
    if (!m_document->syntaxOk() || m_document->errorCount() > 0)
        return Status::failure(planErrors(*m_document, "replaying its trace"));
    Result<std::unique_ptr<monitor::ReplaySession>> session = monitor::ReplaySession::load(
        std::make_shared<lang::Program>(m_document->program()), tracePath.toStdString());
    if (!session.ok())
        return Status::failure(session.error());
    m_replayMode =
        new monitor::ReplayMode(std::move(session).value(), this, m_diagramPane->scene());
    showEditingPanels(false);
    m_startRunAction->setEnabled(false);
    m_stopReplayAction->setEnabled(true);
    return succeeded();
}

void MainWindow::stopReplay() {
    if (!m_replayMode)
        return;
    delete m_replayMode;
    m_replayMode = nullptr;
    showEditingPanels(true);
    m_startRunAction->setEnabled(true);
    m_stopReplayAction->setEnabled(false);
}

void MainWindow::startReplayInteractively() {
    const QString path = QFileDialog::getOpenFileName(this, tr("Replay trace"), planFolder(),
                                                      tr("Traces (*.jsonl);;All files (*)"));
    if (path.isEmpty())
        return;
    const Status started = startReplay(path);
    if (!started.ok())
        QMessageBox::warning(this, tr("Replay trace"), QString::fromStdString(started.error()));
}

void MainWindow::showEditingPanels(bool shown) {
    // The diagram is what the operator watches.
    for (QWidget *panel : std::initializer_list<QWidget *>{
             m_textPane, m_paletteDock, m_propertiesDock, m_diagnosticsDock, m_classLibraryDock,
             m_declarationsDock, m_simulationDock})
        panel->setVisible(shown);
}

void MainWindow::goToDiagnostic(int line, int column) {
    m_textView->goToLine(line, column);
    // A diagnostic in a class body shows its node in the body's tab.
    const std::string nodeId =
        m_document->syntaxOk()
            ? editor::diagnosticNodeId(m_document->program(), lang::SourcePos{line, column})
            : std::string();
    const std::string scope = editor::commands::scopeOf(nodeId);
    if (scope.empty())
        m_diagnosticBadges->selectNodeAt(line, column);
    else if (editor::ClassBodyView *tab = m_diagramTabs->openClass(QString::fromStdString(scope)))
        tab->diagnosticBadges()->selectNodeAt(line, column);
    m_textView->setFocus();
}

void MainWindow::documentChanged() {
    setWindowTitle(tr("%1[*] — YALTA Studio").arg(m_document->displayName()));
    setWindowModified(m_document->isModified());
    const int errors = m_document->errorCount();
    const int warnings = m_document->warningCount();
    m_countsLabel->setText((errors == 1 ? tr("1 error") : tr("%1 errors").arg(errors))
                           + QStringLiteral(", ")
                           + (warnings == 1 ? tr("1 warning") : tr("%1 warnings").arg(warnings)));
}

void MainWindow::writeSettings() const {
    QSettings settings = studioSettings();
    settings.setValue(QStringLiteral("mainWindow/geometry"), saveGeometry());
    settings.setValue(QStringLiteral("mainWindow/state"), saveState(kStateVersion));
    settings.setValue(QStringLiteral("mainWindow/splitter"), m_splitter->saveState());
}

} // namespace yalta::studio
