#include "monitor/run_mode.h"

#include "editor/diagram/diagram_scene.h"
#include "editor/diagram/diagram_view.h"
#include "editor/diagram/node_item.h"
#include "monitor/alarm_dock.h"
#include "monitor/breakpoint_dock.h"
#include "monitor/breakpoint_tool.h"
#include "monitor/composite_window.h"
#include "monitor/composite_windows.h"
#include "monitor/diagram_controls.h"
#include "monitor/kb_view.h"
#include "monitor/operator_dock.h"
#include "monitor/rule_badges.h"
#include "monitor/run_session.h"
#include "monitor/run_tool_bar.h"
#include "monitor/status_overlay.h"
#include "monitor/trace_dock.h"
#include "monitor/world_view.h"

#include <QAction>
#include <QMainWindow>
#include <QStatusBar>

namespace yalta::monitor {

RunMode::RunMode(std::unique_ptr<RunSession> session,
                 QMainWindow *window,
                 editor::diagram::DiagramScene *mainScene,
                 editor::diagram::DiagramView *mainView)
    : QObject(window)
    , m_session(std::move(session))
    , m_window(window)
    , m_mainScene(mainScene)
    , m_mainView(mainView)
    , m_overlay(new StatusOverlay(m_session.get(), mainScene, QString(), this))
    , m_toolBar(new RunToolBar(m_session.get(), window))
    , m_operatorDock(new OperatorDock(m_session.get(), window))
    , m_alarmDock(new AlarmDock(m_session.get(), window))
    , m_traceDock(new TraceDock(m_session.get(), window))
    , m_composites(new CompositeWindows(m_session.get(), window, this))
    , m_kbView(new KbView(m_session.get(), window))
    , m_worldView(new WorldView(m_session.get(), window))
    , m_ruleBadges(new RuleBadges(m_session.get(), mainScene, QString(), this))
    , m_follow(new QAction(tr("Follow"), this))
    , m_breakpointTool(
          new BreakpointTool(m_session.get(), window, mainScene, mainView, m_composites, this))
    , m_diagramControls(new DiagramControls(m_session.get(), mainScene, QString(), this)) {
    m_follow->setObjectName(QStringLiteral("followAction"));
    m_follow->setCheckable(true);
    m_follow->setToolTip(tr("Scroll the diagram to each action that starts running"));
    m_toolBar->addSeparator();
    m_toolBar->addAction(m_follow);
    connect(m_session.get(), &RunSession::nodeStatusChanged, this,
            [this](const QString &runId, exec::NodeStatus status) {
                if (!m_follow->isChecked() || status != exec::NodeStatus::Running
                    || runId.contains(QLatin1Char(':')))
                    return;
                if (editor::diagram::NodeItem *item = m_mainScene->nodeItem(runId.toStdString()))
                    m_mainView->ensureVisible(item);
            });
    window->addToolBar(Qt::TopToolBarArea, m_toolBar);
    window->addDockWidget(Qt::RightDockWidgetArea, m_operatorDock);
    window->addDockWidget(Qt::BottomDockWidgetArea, m_alarmDock);
    window->addDockWidget(Qt::BottomDockWidgetArea, m_traceDock);
    window->tabifyDockWidget(m_alarmDock, m_traceDock);
    window->addDockWidget(Qt::RightDockWidgetArea, m_worldView);
    window->addDockWidget(Qt::BottomDockWidgetArea, m_kbView);
    window->tabifyDockWidget(m_traceDock, m_kbView);
    window->tabifyDockWidget(m_alarmDock, m_breakpointTool->dock());
    m_alarmDock->raise();
    window->resizeDocks({m_operatorDock}, {320}, Qt::Horizontal);
    window->resizeDocks({m_operatorDock, m_worldView}, {480, 360}, Qt::Vertical);
    // The bottom tabs as low as in Edit mode, whatever height a simulation left them: the
    // diagram keeps the room (issue 18, a 1280x720 screen).
    window->resizeDocks({m_alarmDock}, {170}, Qt::Vertical);
    m_overlay->showAll();
    connect(m_alarmDock, &AlarmDock::nodeActivated, this, &RunMode::showNode);
    connect(m_breakpointTool->dock(), &BreakpointDock::nodeActivated, this, &RunMode::showNode);
    // A click refused because what it was aimed at changed: a word in the status bar.
    const auto tell = [this](const QString &why) {
        m_window->statusBar()->showMessage(why, 5000);
    };
    connect(m_operatorDock, &OperatorDock::refused, this, tell);
    connect(m_diagramControls, &DiagramControls::refused, this, tell);
    connect(m_composites, &CompositeWindows::windowOpened, this,
            [this, tell](const QString &actId) {
                auto *controls =
                    new DiagramControls(m_session.get(), m_composites->window(actId)->scene(),
                                        actId + QLatin1Char(':'), m_composites->window(actId));
                connect(controls, &DiagramControls::refused, this, tell);
            });
}

RunMode::~RunMode() {
    // The panels listen to the session: they go first.
    delete m_breakpointTool;
    for (const auto &[id, w] : m_composites->windows())
        delete w;
    delete m_toolBar;
    delete m_operatorDock;
    delete m_alarmDock;
    delete m_traceDock;
    delete m_kbView;
    delete m_worldView;
    if (m_mainScene) {
        m_mainScene->clearStatuses();
        m_ruleBadges->clear();
    }
}

void RunMode::showNode(const QString &runId) {
    if (CompositeWindow *inner = m_composites->reveal(runId)) {
        const QString local = runId.section(QLatin1Char(':'), -1);
        if (editor::diagram::NodeItem *item = inner->scene()->nodeItem(local.toStdString()))
            inner->view()->centerOn(item);
        return;
    }
    m_mainScene->selectIds({runId.toStdString()});
    if (editor::diagram::NodeItem *item = m_mainScene->nodeItem(runId.toStdString()))
        m_mainView->centerOn(item);
}

} // namespace yalta::monitor
