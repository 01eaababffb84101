#pragma once

#include "exec/node_status.h"

#include <QObject>
#include <QString>
#include <set>

namespace yalta::monitor {

class RunSession;

// The breakpoints of a live run (gui.md §3, issue 6 item 7), by run-time id: when a node
// that has one starts running or traps, the run pauses after the reaction that did it,
// and hit() says which node and why. Owned by Run mode; the marks on the diagrams and the
// breakpoint dock show the set.
class Breakpoints : public QObject {
    Q_OBJECT

public:
    explicit Breakpoints(RunSession *session, QObject *parent = nullptr);

    const std::set<QString> &ids() const { return m_ids; }
    bool contains(const QString &runId) const { return m_ids.count(runId) > 0; }
    void toggle(const QString &runId);
    void remove(const QString &runId);

signals:
    void changed();
    void hit(const QString &runId, yalta::exec::NodeStatus status);

private:
    void statusChanged(const QString &runId, exec::NodeStatus status);

    RunSession *m_session;
    std::set<QString> m_ids;
};

} // namespace yalta::monitor
