#pragma once

#include "exec/node_status.h"
#include "lang/action_classes.h"

#include <QObject>
#include <QString>
#include <map>
#include <set>
#include <string>

namespace yalta::editor::diagram {
class DiagramScene;
}

namespace yalta::monitor {

class RuleBadge;
class RunSession;

// The rules on one diagram's running actions (gui.md §3), beside its StatusOverlay and
// with the same prefix: an action that starts running gets a RuleBadge when its class
// declares rules; the session's ruleTriggered flags the rule on it; the badge goes when
// the action is done or skipped (a trapped action keeps it: the operator sees why). The
// action behind a node is known only once the reaction is over (the interpreter's
// waiting list), so new badges are made on `reacted`.
class RuleBadges : public QObject {
    Q_OBJECT

public:
    RuleBadges(RunSession *session,
               editor::diagram::DiagramScene *scene,
               QString prefix,
               QObject *parent = nullptr);

    // The badge on a node of this diagram (local id), nullptr when it has none.
    RuleBadge *badge(const std::string &localId) const;
    // Badges for the actions already running, for a diagram that opens during the run.
    void showAll();
    // Takes every badge off the diagram (leaving Run mode: the scene stays for editing).
    void clear();

private:
    QString localId(const QString &runId) const;
    void statusChanged(const QString &runId, exec::NodeStatus status);
    void resolve();
    void fired(double time, const QString &action, const QString &rule);
    void remove(const std::string &localId);

    RunSession *m_session;
    editor::diagram::DiagramScene *m_scene;
    QString m_prefix;
    lang::ActionClasses m_classes;
    std::set<std::string> m_starting;            // local ids, until the reaction is over
    std::map<std::string, std::string> m_byPath; // action instance path -> local id
};

} // namespace yalta::monitor
