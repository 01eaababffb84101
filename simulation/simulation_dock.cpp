#include "simulation/simulation_dock.h"

#include "editor/diagram/diagram_export.h"
#include "editor/diagram/diagram_scene.h"
#include "editor/diagram/node_item.h"
#include "editor/plan_document.h"
#include "simulation/action_node.h"
#include "simulation/chart_scene.h"
#include "simulation/chart_view.h"
#include "simulation/simulation_job.h"
#include "simulation/witness_lines.h"

#include <QAction>
#include <QComboBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QGraphicsView>
#include <QHBoxLayout>
#include <QLabel>
#include <QLayout>
#include <QLineEdit>
#include <QListWidget>
#include <QMainWindow>
#include <QMessageBox>
#include <QScrollBar>
#include <QSpinBox>
#include <QSplitter>
#include <QTimer>
#include <QToolButton>
#include <QVBoxLayout>
#include <cmath>

namespace yalta::simulation {

namespace {

QToolButton *buttonFor(QAction *action, QWidget *parent) {
    auto *button = new QToolButton(parent);
    button->setDefaultAction(action);
    button->setToolButtonStyle(Qt::ToolButtonTextOnly);
    return button;
}

} // namespace

SimulationDock::SimulationDock(editor::PlanDocument *document,
                               editor::diagram::DiagramScene *diagram,
                               QWidget *parent)
    : QDockWidget(tr("Simulation"), parent)
    , m_document(document)
    , m_diagram(diagram)
    , m_job(new SimulationJob(this))
    , m_chart(new ChartScene(this))
    , m_view(new ChartView(m_chart))
    , m_witness(new QListWidget)
    , m_status(new QLabel)
    , m_runAction(new QAction(tr("&Run Simulation"), this))
    , m_exploreAction(new QAction(tr("&Explore Choices"), this))
    , m_cancelAction(new QAction(tr("&Cancel Simulation"), this))
    , m_zoomInAction(new QAction(tr("Zoom In Time"), this))
    , m_zoomOutAction(new QAction(tr("Zoom Out Time"), this))
    , m_fitAction(new QAction(tr("Fit Time"), this))
    , m_exportAction(new QAction(tr("Export Chart…"), this)) {
    setObjectName(QStringLiteral("simulationDock"));
    m_runAction->setObjectName(QStringLiteral("runSimulationAction"));
    m_runAction->setShortcut(QKeySequence(Qt::Key_F6));
    m_runAction->setStatusTip(tr("Simulate the plan once with the chosen durations"));
    m_exploreAction->setObjectName(QStringLiteral("exploreSimulationAction"));
    m_exploreAction->setShortcut(QKeySequence(Qt::SHIFT | Qt::Key_F6));
    m_exploreAction->setStatusTip(
        tr("Search the alternatives and duration bounds for a good execution"));
    m_cancelAction->setObjectName(QStringLiteral("cancelSimulationAction"));
    m_cancelAction->setStatusTip(tr("Stop the exploration going on"));
    m_cancelAction->setEnabled(false);
    m_zoomInAction->setStatusTip(tr("Show less time, in more detail (Ctrl+wheel)"));
    m_zoomOutAction->setStatusTip(tr("Show more time (Ctrl+wheel)"));
    m_fitAction->setStatusTip(tr("Fit the whole run in the view's width"));
    m_exportAction->setStatusTip(tr("Write the chart as SVG or PNG"));
    m_exportAction->setEnabled(false);

    m_witness->setObjectName(QStringLiteral("simulationWitness"));
    m_witness->setToolTip(tr("The witness of the search (alternative -> branch, durations), "
                             "or why each explored choice failed"));
    m_status->setObjectName(QStringLiteral("simulationStatus"));
    m_status->setWordWrap(true);
    m_status->setTextInteractionFlags(Qt::TextSelectableByMouse);

    auto *content = new QWidget;
    auto *layout = new QVBoxLayout(content);
    layout->setContentsMargins(4, 4, 4, 4);
    layout->addWidget(createControls());
    layout->addWidget(m_status);
    auto *splitter = new QSplitter(Qt::Horizontal);
    splitter->addWidget(m_view);
    splitter->addWidget(m_witness);
    splitter->setStretchFactor(0, 3);
    splitter->setStretchFactor(1, 1);
    splitter->setSizes({900, 300});
    // Failure reasons are long: wrap them rather than scroll sideways.
    m_witness->setWordWrap(true);
    m_witness->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    layout->addWidget(splitter, 1);
    setWidget(content);

    connect(m_runAction, &QAction::triggered, this, [this] { simulate(false); });
    connect(m_exploreAction, &QAction::triggered, this, [this] { simulate(true); });
    connect(m_cancelAction, &QAction::triggered, this, &SimulationDock::cancel);
    connect(m_zoomInAction, &QAction::triggered, m_view, &ChartView::zoomIn);
    connect(m_zoomOutAction, &QAction::triggered, m_view, &ChartView::zoomOut);
    connect(m_fitAction, &QAction::triggered, m_view, &ChartView::fitTime);
    connect(m_exportAction, &QAction::triggered, this, &SimulationDock::exportInteractively);
    connect(m_job, &SimulationJob::finished, this, &SimulationDock::jobFinished);
    connect(m_chart, &ChartScene::actionActivated, this, &SimulationDock::selectAction);
    connect(m_document, &editor::PlanDocument::changed, this, [this] {
        if (m_chart->hasResult() && !isRunning())
            showStatus(m_summary + tr(" — the plan has changed since"), false);
    });
    showStatus(tr("Run simulates the plan once; Explore searches for a good execution."), false);
    // Once the raised tab is laid out: its height is known then.
    connect(this, &QDockWidget::visibilityChanged, this, [this](bool visible) {
        if (visible)
            QTimer::singleShot(0, this, [this] { showRows(); });
        else
            m_view->setMinimumHeight(0);
    });
}

// The chart's least height while the view is in front: the main window makes the room
// (resizeDocks() alone gave a few pixels where the dock areas met). Behind another tab the
// least height goes, so that the Diagnostics tab does not keep it.
void SimulationDock::showRows(int rows) {
    const int wanted =
        static_cast<int>(std::ceil(ChartScene::kAxisHeight + rows * ChartScene::kRowHeight));
    // The frame, and the time scroll bar under the rows.
    const int chrome =
        2 * m_view->frameWidth() + m_view->horizontalScrollBar()->sizeHint().height();
    m_view->setMinimumHeight(rows > 0 && isVisible() ? wanted + chrome : 0);
}

SimulationDock::~SimulationDock() {
    // A dock may be hidden on its way out, its chart view gone: no showRows() then.
    disconnect(this, &QDockWidget::visibilityChanged, this, nullptr);
}

QWidget *SimulationDock::createControls() {
    // Two rows, the inputs and the commands: in one the dock was 1,290 px wide at least,
    // and so was the window (issue 18: it must fit a 1280x720 screen).
    auto *controls = new QWidget;
    auto *rows = new QVBoxLayout(controls);
    rows->setContentsMargins(0, 0, 0, 0);
    auto *row = new QHBoxLayout;
    rows->addLayout(row);

    m_durations = new QComboBox;
    m_durations->setObjectName(QStringLiteral("simulationDurations"));
    m_durations->addItem(tr("min"), static_cast<int>(sim::DurationMode::Min));
    m_durations->addItem(tr("mid"), static_cast<int>(sim::DurationMode::Mid));
    m_durations->addItem(tr("max"), static_cast<int>(sim::DurationMode::Max));
    m_durations->setCurrentIndex(1);
    m_durations->setToolTip(tr("Which point of each action's (duration MIN MAX) it takes"));
    row->addWidget(new QLabel(tr("Durations:")));
    row->addWidget(m_durations);

    m_world = new QLineEdit;
    m_world->setObjectName(QStringLiteral("simulationWorld"));
    m_world->setPlaceholderText(tr("the embedded world"));
    m_world->setToolTip(tr("A world file (JSON); empty: the embedded world"));
    row->addWidget(new QLabel(tr("World:")));
    row->addWidget(m_world, 1);
    auto *worldButton = new QToolButton;
    worldButton->setText(QStringLiteral("…"));
    worldButton->setToolTip(tr("Choose a world file"));
    connect(worldButton, &QToolButton::clicked, this, &SimulationDock::browseWorld);
    row->addWidget(worldButton);

    m_script = new QLineEdit;
    m_script->setObjectName(QStringLiteral("simulationScript"));
    m_script->setPlaceholderText(tr("no script"));
    m_script->setToolTip(tr("An environment script: events and operator answers"));
    row->addWidget(new QLabel(tr("Script:")));
    row->addWidget(m_script, 1);
    auto *scriptButton = new QToolButton;
    scriptButton->setText(QStringLiteral("…"));
    scriptButton->setToolTip(tr("Choose an environment script"));
    connect(scriptButton, &QToolButton::clicked, this, &SimulationDock::browseScript);
    row->addWidget(scriptButton);

    m_budget = new QSpinBox;
    m_budget->setObjectName(QStringLiteral("simulationBudget"));
    m_budget->setRange(1, 10'000'000);
    m_budget->setValue(10'000);
    m_budget->setGroupSeparatorShown(true);
    m_budget->setToolTip(tr("How many executions Explore may run at most"));
    row->addWidget(new QLabel(tr("Budget:")));
    row->addWidget(m_budget);

    auto *commands = new QHBoxLayout;
    rows->addLayout(commands);
    commands->addWidget(buttonFor(m_runAction, controls));
    commands->addWidget(buttonFor(m_exploreAction, controls));
    commands->addWidget(buttonFor(m_cancelAction, controls));
    commands->addSpacing(12);
    commands->addWidget(buttonFor(m_zoomInAction, controls));
    commands->addWidget(buttonFor(m_zoomOutAction, controls));
    commands->addWidget(buttonFor(m_fitAction, controls));
    commands->addWidget(buttonFor(m_exportAction, controls));
    commands->addStretch(1);
    return controls;
}

Status SimulationDock::simulate(bool explore) {
    if (isRunning())
        return Status::failure("a simulation is already running");
    SimulationSettings chosen = settings();
    chosen.explore = explore;
    Result<SimulationRequest> request = prepareSimulation(*m_document, chosen);
    if (!request) {
        showStatus(tr("Cannot simulate: %1").arg(QString::fromStdString(request.error())), true);
        return Status::failure(request.error());
    }
    m_job->start(std::move(request).value());
    setRunning(true);
    showStatus(explore ? tr("Exploring…") : tr("Simulating…"), false);
    return succeeded();
}

void SimulationDock::cancel() {
    m_job->cancel();
}

bool SimulationDock::isRunning() const {
    return m_job->isRunning();
}

SimulationSettings SimulationDock::settings() const {
    SimulationSettings s;
    s.durations = static_cast<sim::DurationMode>(m_durations->currentData().toInt());
    s.worldPath = m_world->text().trimmed().toStdString();
    s.scriptPath = m_script->text().trimmed().toStdString();
    s.budget = m_budget->value();
    return s;
}

void SimulationDock::setDurations(sim::DurationMode mode) {
    m_durations->setCurrentIndex(m_durations->findData(static_cast<int>(mode)));
}

void SimulationDock::setWorldPath(const QString &path) {
    m_world->setText(path);
}

void SimulationDock::setScriptPath(const QString &path) {
    m_script->setText(path);
}

void SimulationDock::setBudget(int budget) {
    m_budget->setValue(budget);
}

void SimulationDock::showStatus(const QString &text, bool error) {
    m_status->setText(text);
    m_status->setStyleSheet(error ? QStringLiteral("color: #c62828;") : QString());
}

void SimulationDock::setRunning(bool running) {
    m_runAction->setEnabled(!running);
    m_exploreAction->setEnabled(!running);
    m_cancelAction->setEnabled(running);
}

void SimulationDock::jobFinished() {
    setRunning(false);
    const Result<SimulationOutcome> &outcome = *m_job->outcome();
    m_witness->clear();
    if (!outcome) {
        // A script line's or the world's error, found as the run reached it.
        std::string where = settings().scriptPath.empty() ? "script" : settings().scriptPath;
        showStatus(tr("Cannot simulate: %1: %2")
                       .arg(QString::fromStdString(where), QString::fromStdString(outcome.error())),
                   true);
        emit finished();
        return;
    }
    const SimulationOutcome &done = outcome.value();
    m_chart->showResult(*done.program, done.result);
    m_view->fitTime();
    m_witness->addItems(witnessLines(done));
    const bool good = done.explored ? done.explored->found : done.result.completed();
    m_summary = outcomeSummary(done);
    showStatus(m_summary, !good);
    m_exportAction->setEnabled(true);
    showRows(); // the result in sight, whatever the dock's height was when it came forward
    emit finished();
}

void SimulationDock::selectAction(const QString &path) {
    std::optional<std::string> id = actionNodeId(m_document->program(), path.toStdString());
    if (!id)
        return; // the plan has changed since: that instance is gone
    m_diagram->selectIds({*id});
    if (editor::diagram::NodeItem *item = m_diagram->nodeItem(*id))
        for (QGraphicsView *view : m_diagram->views())
            view->ensureVisible(item);
}

bool SimulationDock::exportTo(const QString &path, QString *error) {
    const bool svg =
        QFileInfo(path).suffix().compare(QLatin1String("svg"), Qt::CaseInsensitive) == 0;
    const Status written = svg ? editor::diagram::exportSvg(*m_chart, path)
                               : editor::diagram::exportPng(*m_chart, path);
    if (!written.ok() && error)
        *error = QString::fromStdString(written.error());
    return written.ok();
}

void SimulationDock::browseWorld() {
    const QString path = QFileDialog::getOpenFileName(this, tr("World file"), m_world->text(),
                                                      tr("World files (*.json);;All files (*)"));
    if (!path.isEmpty())
        m_world->setText(path);
}

void SimulationDock::browseScript() {
    const QString path =
        QFileDialog::getOpenFileName(this, tr("Environment script"), m_script->text(),
                                     tr("Environment scripts (*.env);;All files (*)"));
    if (!path.isEmpty())
        m_script->setText(path);
}

void SimulationDock::exportInteractively() {
    const QString base = QFileInfo(m_document->filePath()).completeBaseName();
    const QString path =
        QFileDialog::getSaveFileName(this, tr("Export chart"),
                                     base.isEmpty() ? QStringLiteral("simulation.svg")
                                                    : base + QStringLiteral("-simulation.svg"),
                                     tr("SVG drawing (*.svg);;PNG image (*.png)"));
    if (path.isEmpty())
        return;
    QString error;
    if (!exportTo(path, &error))
        QMessageBox::warning(this, tr("Export chart"), error);
}

} // namespace yalta::simulation
