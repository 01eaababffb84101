#pragma once

#include "exec/interpreter.h"

#include <QString>
#include <functional>
#include <string>
#include <vector>

namespace yalta::monitor {

class RunSession;

// One thing the operator can press now (gui.md §3), the same in the Operator dock and on
// the diagram: the button's object name ("branch_1_2", "event_e", "redo_a",
// "confirm_a"), label and tooltip, whether it can be pressed now, and the RunSession call
// it makes.
struct OperatorChoice {
    QString name;
    QString text;
    QString tip;
    bool enabled = true;
    std::function<void()> press;
};

// What a waiting node offers: each branch of a pending alternative (altNodeId: the
// alternative in the session's program, for its branch count), Send for an awaited
// event, Redo / Back / Terminate for a trapped action, End / Terminate for a manual one,
// Stop for a running one; nothing for the rest.
std::vector<OperatorChoice>
choicesFor(RunSession *session, const exec::Waiting &waiting, const std::string &altNodeId);
// Confirm for an action whose `semi` start awaits the operator.
OperatorChoice confirmChoice(RunSession *session, const std::string &action);

} // namespace yalta::monitor
