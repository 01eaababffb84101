#pragma once

#include "kb/action_scope.h"
#include "kb/control_request.h"
#include "kb/knowledge_base.h"
#include "lang/expr.h"

#include <string>
#include <vector>

namespace yalta::kb {

// Applies one effect (language.md §4) in an action's scope: add/del/set change the
// knowledge base; alarm, stop, end, backup and interrupt become requests to the
// controller. An effect that cannot be evaluated changes nothing and becomes an alarm
// that says why (a run-time type error is an alarm, never a crash).
void applyEffect(const lang::Effect &effect,
                 const ActionScope &scope,
                 KnowledgeBase &kb,
                 const std::string &action,
                 const std::string &rule,
                 std::vector<ControlRequest> &requests);

} // namespace yalta::kb
