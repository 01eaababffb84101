#include "monitor/composite_windows.h"

#include "editor/diagram/diagram_scene.h"
#include "monitor/composite_window.h"
#include "monitor/run_node.h"
#include "monitor/status_feed.h"

#include <QMainWindow>

namespace yalta::monitor {

CompositeWindows::CompositeWindows(StatusFeed *session, QMainWindow *window, QObject *parent)
    : QObject(parent)
    , m_session(session)
    , m_window(window) {
    connect(session, &StatusFeed::nodeStatusChanged, this, &CompositeWindows::statusChanged);
}

CompositeWindow *CompositeWindows::window(const QString &actId) const {
    auto it = m_windows.find(actId);
    return it == m_windows.end() ? nullptr : it->second;
}

CompositeWindow *CompositeWindows::open(const QString &actId) {
    if (CompositeWindow *existing = window(actId)) {
        existing->show();
        existing->raise();
        return existing;
    }
    const lang::Program &program = m_session->program();
    const RunNode node = findRunNode(program, actId.toStdString());
    const lang::ClassDecl *cls = compositeClassOf(program, node);
    // A backup plan (control.md §2) opens like any composite: its instance is its name.
    const lang::ClassDecl *backup = cls ? nullptr : backupClassOf(program, actId.toStdString());
    if (!cls && !backup)
        return nullptr;
    const QString instance =
        cls ? QString::fromStdString(node.node->name.text) : actId.section(QLatin1Char('/'), 0, 0);
    auto *created = new CompositeWindow(m_session, actId, instance, cls ? *cls : *backup, m_window);
    // A tab beside the other composites' (the last one still docked), else the left dock
    // area's first: the plan's diagram keeps the middle.
    CompositeWindow *beside = nullptr;
    for (const auto &[id, w] : m_windows)
        if (!w->isFloating() && m_window->dockWidgetArea(w) == Qt::LeftDockWidgetArea)
            beside = w;
    m_windows[actId] = created;
    if (m_window) {
        m_window->addDockWidget(Qt::LeftDockWidgetArea, created);
        if (beside)
            m_window->tabifyDockWidget(beside, created);
        else
            m_window->resizeDocks({created}, {m_window->width() * 2 / 5}, Qt::Horizontal);
    }
    created->show();
    created->raise();
    emit windowOpened(actId);
    return created;
}

void CompositeWindows::statusChanged(const QString &runId, exec::NodeStatus status) {
    using exec::NodeStatus;
    const bool starts = status == NodeStatus::Running;
    const bool ends = status == NodeStatus::Done || status == NodeStatus::Skipped;
    if (!starts && !ends)
        return;
    CompositeWindow *existing = window(runId);
    if (starts) {
        if (existing)
            existing->setEnded(false); // a loop runs it again
        else
            open(runId); // null for a node that is not a composite act
        return;
    }
    if (existing && !existing->ended()) {
        existing->setEnded(true);
        emit windowEnded(runId);
    }
}

CompositeWindow *CompositeWindows::reveal(const QString &runId) {
    const QStringList parts = runId.split(QLatin1Char(':'));
    CompositeWindow *inner = nullptr;
    QString actId;
    for (int i = 0; i + 1 < parts.size(); ++i) {
        actId += (i ? QStringLiteral(":") : QString()) + parts[i];
        if (CompositeWindow *w = open(actId))
            inner = w;
        else
            return nullptr;
    }
    if (inner)
        inner->scene()->selectIds({parts.last().toStdString()});
    return inner;
}

} // namespace yalta::monitor
