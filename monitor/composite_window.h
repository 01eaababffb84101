#pragma once

#include <QDockWidget>

class QLabel;

namespace yalta::lang {
struct ClassDecl;
struct Program;
} // namespace yalta::lang

namespace yalta::editor::diagram {
class DiagramScene;
class DiagramView;
} // namespace yalta::editor::diagram

namespace yalta::monitor {

class RuleBadges;
class RunSession;
class StatusFeed;
class StatusOverlay;

// The window of one running composite action (gui.md §3): its class body's diagram, with
// the statuses of the body's nodes (run-time ids "ACTID:..."), live. A header says whether
// the action still runs or has ended. A dock of the main window (issue 18), tabbed with
// the other composites' beside the plan's diagram and floated on demand; closing only
// hides it: CompositeWindows reopens it.
class CompositeWindow : public QDockWidget {
    Q_OBJECT

public:
    CompositeWindow(StatusFeed *session,
                    const QString &actId,
                    const QString &instance,
                    const lang::ClassDecl &cls,
                    QWidget *parent = nullptr);

    const QString &actId() const { return m_actId; }
    editor::diagram::DiagramScene *scene() const { return m_scene; }
    editor::diagram::DiagramView *view() const { return m_view; }
    RuleBadges *ruleBadges() const { return m_rules; } // null in a replay
    bool ended() const { return m_ended; }
    void setEnded(bool ended);

private:
    QString m_actId;
    QString m_instance;
    editor::diagram::DiagramScene *m_scene;
    editor::diagram::DiagramView *m_view;
    StatusOverlay *m_overlay;
    RuleBadges *m_rules;
    QLabel *m_header;
    bool m_ended = false;
};

} // namespace yalta::monitor
