#include "monitor/breakpoints.h"

#include "monitor/run_session.h"

namespace yalta::monitor {

Breakpoints::Breakpoints(RunSession *session, QObject *parent)
    : QObject(parent)
    , m_session(session) {
    connect(session, &StatusFeed::nodeStatusChanged, this, &Breakpoints::statusChanged);
}

void Breakpoints::toggle(const QString &runId) {
    if (!m_ids.erase(runId))
        m_ids.insert(runId);
    emit changed();
}

void Breakpoints::remove(const QString &runId) {
    if (m_ids.erase(runId))
        emit changed();
}

void Breakpoints::statusChanged(const QString &runId, exec::NodeStatus status) {
    if (!contains(runId)
        || (status != exec::NodeStatus::Running && status != exec::NodeStatus::Trapped))
        return;
    // Called from inside the reaction: the session stops advancing once it is over.
    m_session->clock().pause();
    emit hit(runId, status);
}

} // namespace yalta::monitor
