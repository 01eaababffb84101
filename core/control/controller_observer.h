#pragma once

#include "exec/interpreter.h"
#include "kb/change.h"
#include "kb/rule_firing.h"

#include <string>
#include <vector>

namespace yalta::control {

// Everything the execution controller does, in order (control.md §6): the reactions, and
// beside them the knowledge base's changes, the rules that fired, what the robot did, the
// alarms and the operator's inputs. The trace writer and the monitor listen to it.
class ControllerObserver {
public:
    virtual ~ControllerObserver() = default;
    virtual void reaction(long long step,
                          double time,
                          const std::vector<exec::Signal> &inputs,
                          const exec::Reaction &reaction) = 0;
    // A reaction of the backup plan `backup` (control.md §2); by default, any reaction.
    virtual void backupReaction(const std::string &backup,
                                long long step,
                                double time,
                                const std::vector<exec::Signal> &inputs,
                                const exec::Reaction &reaction) {
        (void)backup;
        this->reaction(step, time, inputs, reaction);
    }
    virtual void kbChanged(const kb::Change &change) { (void)change; }
    virtual void ruleFired(const kb::RuleFiring &firing) { (void)firing; }
    // `what`: start, stop, back, cancel, end, fail, fault, confirm.
    virtual void robot(double time,
                       const std::string &action,
                       const std::string &what,
                       const std::string &reason) {
        (void)time, (void)action, (void)what, (void)reason;
    }
    // `cause`: the alarm's word (pre, interrupt, late, early, rule, error) and its reason.
    virtual void alarm(double time,
                       const std::string &action,
                       const std::string &cause,
                       const std::string &reason) {
        (void)time, (void)action, (void)cause, (void)reason;
    }
    virtual void operatorInput(double time, const exec::Signal &input) { (void)time, (void)input; }
    // An edit the operator made outside the plan's signals (the KB view, the teleoperation
    // pad's grasp and release), in words: "set male.position = (vec 0.5 0 0)".
    virtual void operatorEdit(double time, const std::string &what) { (void)time, (void)what; }
};

} // namespace yalta::control
