#pragma once

#include <QObject>
#include <QPointer>
#include <QString>
#include <memory>
#include <set>

class QMainWindow;

namespace yalta::editor::diagram {
class DiagramScene;
}

namespace yalta::monitor {

class CompositeWindows;
class ReplayDock;
class ReplaySession;
class StatusOverlay;

// The replay of a recorded trace in a main window (gui.md §3): the statuses of its
// ReplaySession on the main diagram, a window per composite as in a live run, and the
// timeline dock; all taken out again when it is destroyed.
class ReplayMode : public QObject {
    Q_OBJECT

public:
    ReplayMode(std::unique_ptr<ReplaySession> session,
               QMainWindow *window,
               editor::diagram::DiagramScene *mainScene);
    ~ReplayMode() override;

    ReplaySession *session() const { return m_session.get(); }
    ReplayDock *dock() const { return m_dock; }
    CompositeWindows *compositeWindows() const { return m_composites; }

private:
    std::unique_ptr<ReplaySession> m_session;
    QPointer<editor::diagram::DiagramScene> m_mainScene;
    StatusOverlay *m_overlay;
    ReplayDock *m_dock;
    CompositeWindows *m_composites;
    std::set<QString> m_rewound; // windows hidden by going back past their start
};

} // namespace yalta::monitor
