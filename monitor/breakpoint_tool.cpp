#include "monitor/breakpoint_tool.h"

#include "editor/diagram/diagram_scene.h"
#include "editor/diagram/diagram_view.h"
#include "monitor/breakpoint_dock.h"
#include "monitor/breakpoint_marks.h"
#include "monitor/breakpoints.h"
#include "monitor/composite_window.h"
#include "monitor/composite_windows.h"
#include "monitor/run_session.h"

#include <QAction>
#include <QApplication>
#include <QMainWindow>

namespace yalta::monitor {

BreakpointTool::BreakpointTool(RunSession *session,
                               QMainWindow *window,
                               editor::diagram::DiagramScene *mainScene,
                               editor::diagram::DiagramView *mainView,
                               CompositeWindows *composites,
                               QObject *parent)
    : QObject(parent)
    , m_breakpoints(new Breakpoints(session, this))
    , m_dock(new BreakpointDock(m_breakpoints, session->program(), window))
    , m_mainScene(mainScene)
    , m_composites(composites)
    , m_toggle(new QAction(tr("Toggle Breakpoint"), this)) {
    m_toggle->setObjectName(QStringLiteral("toggleBreakpointAction"));
    m_toggle->setShortcut(QKeySequence(Qt::Key_F9));
    m_toggle->setShortcutContext(Qt::ApplicationShortcut); // the composite windows too
    m_toggle->setToolTip(tr("Pause the run when the selected node starts or traps (F9)"));
    connect(m_toggle, &QAction::triggered, this, &BreakpointTool::toggleSelected);
    window->addAction(m_toggle);
    window->addDockWidget(Qt::BottomDockWidgetArea, m_dock);
    addTo(mainView);
    new BreakpointMarks(m_breakpoints, mainScene, QString(), this);
    connect(composites, &CompositeWindows::windowOpened, this, [this](const QString &actId) {
        CompositeWindow *w = m_composites->window(actId);
        new BreakpointMarks(m_breakpoints, w->scene(), actId + QLatin1Char(':'), this);
        addTo(w->view());
    });
}

BreakpointTool::~BreakpointTool() {
    delete m_dock; // it listens to the set
}

void BreakpointTool::addTo(editor::diagram::DiagramView *view) {
    view->addAction(m_toggle);
    view->setContextMenuPolicy(Qt::ActionsContextMenu);
}

void BreakpointTool::toggleSelected() {
    editor::diagram::DiagramScene *scene = m_mainScene;
    QString prefix;
    for (const auto &[actId, w] : m_composites->windows()) {
        if (w->isActiveWindow()) {
            scene = w->scene();
            prefix = actId + QLatin1Char(':');
        }
    }
    if (!scene)
        return;
    for (const std::string &id : scene->selectedIds())
        m_breakpoints->toggle(prefix + QString::fromStdString(id));
}

} // namespace yalta::monitor
