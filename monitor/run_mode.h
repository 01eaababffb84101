#pragma once

#include <QObject>
#include <QPointer>
#include <QString>
#include <memory>

class QAction;
class QMainWindow;

namespace yalta::editor::diagram {
class DiagramScene;
class DiagramView;
} // namespace yalta::editor::diagram

namespace yalta::monitor {

class AlarmDock;
class BreakpointTool;
class CompositeWindows;
class KbView;
class DiagramControls;
class OperatorDock;
class RuleBadges;
class RunSession;
class RunToolBar;
class StatusOverlay;
class TraceDock;
class WorldView;

// Run mode in a main window (gui.md §3): it takes a RunSession and puts its controls
// into the window — the Run tool bar, the operator, alarm and trace docks, the statuses
// on the window's main diagram and a window per running composite — and takes them out
// again when it is destroyed. Clicking an alarm shows its node, opening the composite
// windows that lead to it. On request the main view follows the running actions.
class RunMode : public QObject {
    Q_OBJECT

public:
    RunMode(std::unique_ptr<RunSession> session,
            QMainWindow *window,
            editor::diagram::DiagramScene *mainScene,
            editor::diagram::DiagramView *mainView);
    ~RunMode() override;

    RunSession *session() const { return m_session.get(); }
    RunToolBar *toolBar() const { return m_toolBar; }
    OperatorDock *operatorDock() const { return m_operatorDock; }
    AlarmDock *alarmDock() const { return m_alarmDock; }
    TraceDock *traceDock() const { return m_traceDock; }
    CompositeWindows *compositeWindows() const { return m_composites; }
    KbView *kbView() const { return m_kbView; }
    WorldView *worldView() const { return m_worldView; }
    RuleBadges *ruleBadges() const { return m_ruleBadges; } // the main diagram's
    BreakpointTool *breakpointTool() const { return m_breakpointTool; }
    // The operator's buttons on the main diagram (each composite window has its own).
    DiagramControls *diagramControls() const { return m_diagramControls; }

    // Selects the node of a run-time id where it is drawn and brings it into view.
    void showNode(const QString &runId);
    // Checked: the main view scrolls to each action of the main plan that starts running.
    QAction *followAction() const { return m_follow; }
    // The statuses on the main diagram.
    StatusOverlay *statusOverlay() const { return m_overlay; }

private:
    std::unique_ptr<RunSession> m_session;
    QMainWindow *m_window;
    // Guarded: a window that deletes its children before Run mode takes the scene first.
    QPointer<editor::diagram::DiagramScene> m_mainScene;
    editor::diagram::DiagramView *m_mainView;
    StatusOverlay *m_overlay;
    RunToolBar *m_toolBar;
    OperatorDock *m_operatorDock;
    AlarmDock *m_alarmDock;
    TraceDock *m_traceDock;
    CompositeWindows *m_composites;
    KbView *m_kbView;
    WorldView *m_worldView;
    RuleBadges *m_ruleBadges;
    QAction *m_follow;
    BreakpointTool *m_breakpointTool;
    DiagramControls *m_diagramControls;
};

} // namespace yalta::monitor
