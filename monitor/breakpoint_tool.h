#pragma once

#include <QObject>
#include <QPointer>

class QAction;
class QMainWindow;

namespace yalta::editor::diagram {
class DiagramScene;
class DiagramView;
} // namespace yalta::editor::diagram

namespace yalta::monitor {

class BreakpointDock;
class Breakpoints;
class CompositeWindows;
class RunSession;

// Breakpoints in Run mode: the set, the dock that lists it, the marks on the main diagram
// and on each composite window as it opens, and the Toggle Breakpoint action (F9, and the
// diagrams' context menu) on the node selected in the active diagram. Made by RunMode.
class BreakpointTool : public QObject {
    Q_OBJECT

public:
    BreakpointTool(RunSession *session,
                   QMainWindow *window,
                   editor::diagram::DiagramScene *mainScene,
                   editor::diagram::DiagramView *mainView,
                   CompositeWindows *composites,
                   QObject *parent = nullptr);
    ~BreakpointTool() override;

    Breakpoints *breakpoints() const { return m_breakpoints; }
    BreakpointDock *dock() const { return m_dock; }
    QAction *toggleAction() const { return m_toggle; }
    // Toggles a breakpoint on the nodes selected in the active composite window, or in
    // the main diagram when no composite window is active.
    void toggleSelected();

private:
    void addTo(editor::diagram::DiagramView *view);

    Breakpoints *m_breakpoints;
    BreakpointDock *m_dock;
    QPointer<editor::diagram::DiagramScene> m_mainScene;
    CompositeWindows *m_composites;
    QAction *m_toggle;
};

} // namespace yalta::monitor
