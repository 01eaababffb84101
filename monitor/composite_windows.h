#pragma once

#include "exec/node_status.h"

#include <QObject>
#include <QString>
#include <map>

class QMainWindow;

namespace yalta::monitor {

class CompositeWindow;
class StatusFeed;

// Opens a CompositeWindow when a composite action of the run starts (its act node turns
// running), nested as deep as the plan goes, and marks it ended when the action is done
// or skipped. The windows are docks of `window`, in its left dock area beside the plan's
// diagram (never over it), one tab each, the newest in front; they are kept (hidden when
// closed) so that reveal() can bring one back.
class CompositeWindows : public QObject {
    Q_OBJECT

public:
    CompositeWindows(StatusFeed *session, QMainWindow *window, QObject *parent = nullptr);

    // The window of a composite act node's run-time id, or null if it never started.
    CompositeWindow *window(const QString &actId) const;
    const std::map<QString, CompositeWindow *> &windows() const { return m_windows; }
    // Shows the windows that lead to a node ("0.1:0.2:0.0" opens those of 0.1 and
    // 0.1:0.2) and selects it in the innermost; null when the node is the main plan's.
    CompositeWindow *reveal(const QString &runId);

signals:
    void windowOpened(const QString &actId);
    void windowEnded(const QString &actId);

private:
    void statusChanged(const QString &runId, exec::NodeStatus status);
    CompositeWindow *open(const QString &actId);

    StatusFeed *m_session;
    QMainWindow *m_window;
    std::map<QString, CompositeWindow *> m_windows;
};

} // namespace yalta::monitor
