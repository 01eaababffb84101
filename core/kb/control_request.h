#pragma once

#include <string>

namespace yalta::kb {

enum class RequestKind {
    Alarm,     // a message to the operator (also a rule or effect that could not be evaluated)
    Stop,      // Ract(action, stop) for the rule's action
    End,       // Ract(action, end) for the rule's continuous action
    Backup,    // run the composite instance `text` as a backup plan
    Interrupt, // interrupt the whole plan (control.md §4)
};

// What a rule firing or an action's effects ask of the controller (control.md §2).
struct ControlRequest {
    RequestKind kind = RequestKind::Alarm;
    std::string action; // the action instance whose rule or effects asked; "" plan-wide
    std::string rule;   // the rule that fired; "" for an action's effects
    std::string text;   // Alarm: the message; Backup: the action instance to launch

    bool operator==(const ControlRequest &) const = default;
};

const char *requestKindName(RequestKind kind);

} // namespace yalta::kb
