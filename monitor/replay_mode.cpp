#include "monitor/replay_mode.h"

#include "editor/diagram/diagram_scene.h"
#include "monitor/composite_window.h"
#include "monitor/composite_windows.h"
#include "monitor/replay_dock.h"
#include "monitor/replay_session.h"
#include "monitor/status_feed.h"
#include "monitor/status_overlay.h"

#include <QAction>
#include <QMainWindow>

namespace yalta::monitor {

ReplayMode::ReplayMode(std::unique_ptr<ReplaySession> session,
                       QMainWindow *window,
                       editor::diagram::DiagramScene *mainScene)
    : QObject(window)
    , m_session(std::move(session))
    , m_mainScene(mainScene)
    , m_overlay(new StatusOverlay(m_session.get(), mainScene, QString(), this))
    , m_dock(new ReplayDock(m_session.get(), window))
    , m_composites(new CompositeWindows(m_session.get(), window, this)) {
    window->addDockWidget(Qt::BottomDockWidgetArea, m_dock);
    // Going back to before a composite started takes its window away, as if it had not
    // opened yet; going forward to its start again brings it back.
    connect(m_session.get(), &StatusFeed::nodeStatusChanged, this,
            [this](const QString &runId, exec::NodeStatus status) {
                CompositeWindow *w = m_composites->window(runId);
                if (!w)
                    return;
                using exec::NodeStatus;
                const bool started = status == NodeStatus::Running || status == NodeStatus::Done
                                     || status == NodeStatus::Skipped
                                     || status == NodeStatus::Trapped;
                // Open, even as a tab behind another (its toggle action says so).
                if (m_session->rewinding() && !started && w->toggleViewAction()->isChecked()) {
                    w->hide();
                    m_rewound.insert(runId);
                } else if (!m_session->rewinding() && status == NodeStatus::Running
                           && m_rewound.erase(runId)) {
                    w->show();
                }
            });
    m_overlay->showAll();
}

ReplayMode::~ReplayMode() {
    // The windows and the dock listen to the session: they go first.
    for (const auto &[id, w] : m_composites->windows())
        delete w;
    delete m_dock;
    if (m_mainScene)
        m_mainScene->clearStatuses();
}

} // namespace yalta::monitor
