#pragma once

#include <QDockWidget>

class QLabel;
class QListWidget;
class QPushButton;

namespace yalta::lang {
struct Program;
}

namespace yalta::monitor {

class Breakpoints;

// The list of a run's breakpoints (gui.md §3): one row per node, with its name; Remove
// takes the selected one away, a double-click shows its node; the last breakpoint hit is
// said below the list.
class BreakpointDock : public QDockWidget {
    Q_OBJECT

public:
    BreakpointDock(Breakpoints *breakpoints,
                   const lang::Program &program,
                   QWidget *parent = nullptr);

    QListWidget *list() const { return m_list; }
    QPushButton *removeButton() const { return m_remove; }
    QLabel *hitLabel() const { return m_hit; }

signals:
    void nodeActivated(const QString &runId);

private:
    void refill();
    QString describe(const QString &runId) const;

    Breakpoints *m_breakpoints;
    const lang::Program &m_program;
    QListWidget *m_list;
    QPushButton *m_remove;
    QLabel *m_hit;
};

} // namespace yalta::monitor
