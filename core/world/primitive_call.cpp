#include "world/primitive_call.h"

#include "kb/action_scope.h"

#include <cmath>

namespace yalta::world {

double nominalDuration(const lang::ClassDecl &c) {
    if (!c.duration)
        return 0.0;
    if (std::isinf(c.duration->max))
        return c.duration->min;
    return (c.duration->min + c.duration->max) / 2.0;
}

Result<PrimitiveCall> primitiveCall(const lang::ClassDecl &c,
                                    const kb::ActionInstance &action,
                                    const kb::KnowledgeBase &kb) {
    PrimitiveCall call{action.path, "wait", {}, nominalDuration(c)};
    if (!c.primitive)
        return Result<PrimitiveCall>::success(std::move(call));
    call.primitive = c.primitive->name.text;
    kb::ActionScope scope(action.params);
    for (const lang::Binding &arg : c.primitive->args) {
        Result<expr::Value> v = scope.evaluate(arg.value, kb);
        if (!v)
            return Result<PrimitiveCall>::failure("argument " + arg.name.text + " of "
                                                  + call.primitive + ": " + v.error());
        call.args[arg.name.text] = std::move(v).value();
    }
    return Result<PrimitiveCall>::success(std::move(call));
}

} // namespace yalta::world
