#pragma once

#include "expr/value.h"
#include "kb/action_instance.h"
#include "kb/knowledge_base.h"
#include "lang/declarations.h"
#include "util/result.h"

#include <map>
#include <string>

namespace yalta::world {

// A robot primitive to run for one action instance (control.md §3): its name, its
// arguments evaluated in the action's scope, and the class's nominal duration (what
// insert/align/turn/wait take).
struct PrimitiveCall {
    std::string action;
    std::string primitive;
    std::map<std::string, expr::Value> args;
    double duration = 0.0;
};

// The nominal duration of a class: the middle of (duration MIN MAX), or MIN when MAX is
// inf; 0 without a duration clause.
double nominalDuration(const lang::ClassDecl &c);

// The call for an action of class c: its `primitive` clause evaluated over the knowledge
// base, or `wait` when the class has none (it ends after its nominal duration).
Result<PrimitiveCall> primitiveCall(const lang::ClassDecl &c,
                                    const kb::ActionInstance &action,
                                    const kb::KnowledgeBase &kb);

} // namespace yalta::world
