// Online modification through the controller (semantics.md §9, gui.md §3 "Edit running
// plan"): the controller owns the interpreter; an edit it accepts is logged as the
// operator's, like any other edit of the run.
#include "control/controller.h"

namespace yalta::control {

exec::EditVerdict Controller::verifyEdit(const exec::PlanEdit &edit) const {
    return interpreter().verify(edit);
}

exec::EditVerdict Controller::applyEdit(const exec::PlanEdit &edit) {
    exec::EditVerdict verdict = m_runs.front()->interpreter->apply(edit);
    if (verdict.accepted)
        operatorEdited("online edit of node " + edit.nodeId);
    return verdict;
}

} // namespace yalta::control
