#pragma once

#include "exec/node_status.h"

#include <QObject>
#include <QString>
#include <QTimer>
#include <set>
#include <string>

namespace yalta::editor::diagram {
class DiagramScene;
}

namespace yalta::monitor {

class StatusFeed;

// Shows a run's statuses and loop counts on one diagram (semantics.md §7): the main
// plan's (prefix "") or a composite body's (prefix "ACTID:", the run-time ids of that
// body's nodes). Only the items of the nodes that changed are touched, as the session
// reports them; the nodes of deeper composites belong to their own windows. Owned by the
// widget that shows the scene; the session and the scene must outlive it. Running actions
// are animated (their border pulses, kPulseMs per beat): only their items repaint.
class StatusOverlay : public QObject {
    Q_OBJECT

public:
    static constexpr int kPulseMs = 400;

    StatusOverlay(StatusFeed *session,
                  editor::diagram::DiagramScene *scene,
                  QString prefix,
                  QObject *parent = nullptr);

    // Shows every node's current status, for a diagram that opens while the run goes on.
    void showAll();

private:
    // The scene's id of a run-time id, or a null string when it is not this diagram's.
    QString localId(const QString &runId) const;
    void statusChanged(const QString &runId, exec::NodeStatus status);
    void iterationChanged(const QString &runId, int iteration);
    // Starts or stops the animation of a node after its new status.
    void animate(const std::string &localId, exec::NodeStatus status);
    void beat();

    StatusFeed *m_session;
    editor::diagram::DiagramScene *m_scene;
    QString m_prefix;
    std::set<std::string> m_running; // the animated actions, by local id
    QTimer m_pulse;
    bool m_wide = false;
};

} // namespace yalta::monitor
