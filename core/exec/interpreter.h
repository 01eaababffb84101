#pragma once

#include "exec/node_status.h"
#include "exec/signal.h"
#include "lang/program.h"
#include "util/result.h"
#include "util/subscription.h"

#include <memory>
#include <string>
#include <vector>

namespace yalta::exec {

// An input that no node could consume, and why (semantics.md §3: never lost silently).
struct IgnoredInput {
    Signal signal;
    std::string reason;
};

struct Reaction {
    std::vector<Signal> outputs;  // in firing order
    std::vector<Signal> internal; // Ract(b, again) sent by the plan to its delayed actions
    std::vector<IgnoredInput> ignored;
};

// A node that waits for the environment, for the end-of-run report (cli.md §3).
struct Waiting {
    std::string node;  // stable id
    std::string what;  // action, condition, event, alt
    std::string name;  // instance path, condition, event, alternative number
    std::string state; // delay, await, armed, exec, trap
};

// An online modification (semantics.md §9): replace the node `nodeId` of the main plan's
// term, and everything below it, by `replacement`. Only a node that has not left
// pending can be replaced, and the edited plan must pass the checker.
struct PlanEdit {
    std::string nodeId;
    lang::Node replacement;
};

struct EditVerdict {
    bool accepted = false;
    std::string node; // refused: the node that blocks the edit
    NodeStatus status = NodeStatus::Pending;
    std::string reason; // refused: why
};

// How a checkpoint is continued (semantics.md §8): exactly, with the environment's progress
// restored beside it; or in recovery, every waiting node asking its question again.
enum class ResumeMode { Exact, Recovery };

namespace detail {
class Machine;
}

// The plan as a pure reactive machine (semantics.md): react(inputs) rewrites the
// residual term by the report's rules and returns the outputs; it reads no clock, file,
// knowledge base or robot. Owns its run-time state; the program it runs must outlive it
// and must have passed the checker without error.
class Interpreter {
public:
    // The program is shared with whoever else holds it (a document, a test): online
    // edits change it for them too; a plan that is only run need not be copied.
    explicit Interpreter(std::shared_ptr<lang::Program> program);
    explicit Interpreter(lang::Program program);
    // Continues the run a checkpoint holds (a program with `(checkpoint ...)`, which has
    // passed the checker); a context that does not fit its term is a positioned error.
    // The constructors run any program from its start, states ignored.
    static Result<std::unique_ptr<Interpreter>> resume(std::shared_ptr<lang::Program> checkpoint,
                                                       ResumeMode mode);
    ~Interpreter();
    Interpreter(const Interpreter &) = delete;
    Interpreter &operator=(const Interpreter &) = delete;

    // One reaction: external inputs first, to the nodes waiting when it began (in term
    // order), then every input-free rule until nothing more can fire.
    Reaction react(const std::vector<Signal> &inputs);
    // The same, into a reaction the caller keeps from one call to the next: it is emptied
    // first, and its vectors keep their room (a driver that reacts in a loop then does not
    // allocate them again).
    void react(const std::vector<Signal> &inputs, Reaction &into);

    bool completed() const;
    // A (tq T ...) loop can start another iteration with no input: the next reaction
    // runs at the same time (semantics.md §3).
    bool canMoveWithoutInput() const;
    std::vector<Waiting> waiting() const;
    // A stall in which every waiting node is delayed or armed, and one at least delayed.
    bool deadlocked() const;

    // Between reactions: the run as a checkpoint, a program whose printed text is a valid
    // plan file: the residual term with its states, and `(checkpoint ...)` with the
    // context and `extra`, the items of the run around the interpreter (time, script).
    lang::Program checkpoint(std::vector<lang::SExpr> extra = {}) const;
    // The reactions so far (a resumed run counts on from its checkpoint's step).
    long long step() const;

    NodeStatus status(const std::string &nodeId) const;
    int iterations(const std::string &tqNodeId) const;
    // The observer hears every status change, loop iteration and output until the
    // returned handle goes.
    [[nodiscard]] Subscription observe(InterpreterObserver &observer);

    // Between reactions: would the edit be accepted? If not, which node stops it.
    EditVerdict verify(const PlanEdit &edit) const;
    // Verifies, then swaps the pending part in and recomputes the graph of every running
    // par that contains it; the next reaction runs the edited plan.
    EditVerdict apply(const PlanEdit &edit);

private:
    std::unique_ptr<detail::Machine> m_machine;
};

} // namespace yalta::exec
