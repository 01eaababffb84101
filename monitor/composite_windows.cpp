#include "monitor/composite_windows.h"

#include "editor/diagram/diagram_scene.h"
#include "monitor/composite_window.h"
#include "monitor/run_node.h"
#include "monitor/status_feed.h"

#include <QWidget>

namespace yalta::monitor {

CompositeWindows::CompositeWindows(StatusFeed *session, QWidget *windowParent, QObject *parent)
    : QObject(parent)
    , m_session(session)
    , m_windowParent(windowParent) {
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
    auto *created =
        new CompositeWindow(m_session, actId, instance, cls ? *cls : *backup, m_windowParent);
    m_windows[actId] = created;
    // Cascade the windows by depth and order of opening, so that none hides another whole.
    const int n = static_cast<int>(m_windows.size()) - 1;
    if (m_windowParent)
        created->move(m_windowParent->pos() + QPoint(60 + 40 * n, 80 + 30 * n));
    created->show();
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
