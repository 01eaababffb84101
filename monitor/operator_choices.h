#pragma once

#include "exec/interpreter.h"
#include "util/result.h"

#include <QString>
#include <functional>
#include <string>
#include <vector>

namespace yalta::monitor {

class RunSession;

// One button the operator may press (gui.md §3), the same in the Operator dock and on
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

// One thing that waits (issue 18: buttons keep their places). Its key stays the same as
// long as it waits ("action a.b", "alt 1", "event e", "confirm a"), and so do its choices,
// in number and order: an action always offers Stop, End, Redo, Back and Terminate, those
// that do not apply now disabled; an alternative a Branch per branch; an event Send; a
// `semi` start Confirm. `state` says what the row shows (running, trapped, halted, manual,
// ...): a press is applied only while it is the state shown when the button went down.
struct OperatorRow {
    QString key;
    std::string node; // the node it concerns, by its id in the session's program
    QString label;
    QString state;
    bool waitsForOperator = true; // false for a running action: Stop is offered, not asked
    std::vector<OperatorChoice> choices;
};

// Everything that waits now, in the controller's order, then the confirmations.
std::vector<OperatorRow> operatorRows(RunSession *session);

// Presses the choice `name` of the row `key` if the row still shows `shownState`, the
// state it showed when the button was pressed; else refuses, saying what changed
// ("Stop not sent: a.b is trapped now").
Status pressChoice(RunSession *session,
                   const QString &key,
                   const QString &shownState,
                   const QString &name);

} // namespace yalta::monitor
