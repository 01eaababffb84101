#pragma once

#include <QDockWidget>

class QTableWidget;

namespace yalta::monitor {

class RunSession;

// The alarm log (gui.md §3): one row per alarm of the run — time, action, cause (pre,
// interrupt, late, rule, ...) and reason (the failing precondition, the rule and its
// values). Clicking a row emits nodeActivated() with the node the action ran as, so
// that Run mode selects it and opens the composite windows that lead to it.
class AlarmDock : public QDockWidget {
    Q_OBJECT

public:
    explicit AlarmDock(RunSession *session, QWidget *parent = nullptr);

    QTableWidget *table() const { return m_table; }

signals:
    void nodeActivated(const QString &runId);

private:
    void add(double time,
             const QString &action,
             const QString &cause,
             const QString &reason,
             const QString &nodeId);

    QTableWidget *m_table;
};

} // namespace yalta::monitor
