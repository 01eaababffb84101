#pragma once

#include "exec/node_status.h"
#include "lang/program.h"
#include "util/result.h"

#include <memory>
#include <string>
#include <vector>

namespace yalta::control {

// One node's status as a reaction changed it, for stepping a replay forward (after) and
// back (before).
struct StatusStep {
    std::string node; // run-time id
    exec::NodeStatus before = exec::NodeStatus::Pending;
    exec::NodeStatus after = exec::NodeStatus::Pending;
};

struct IterationStep {
    std::string node;
    int before = 0;
    int after = 0;
};

// One reaction of a recorded run: its inputs and outputs (as the trace has them, in
// toText form) and what it did to the nodes, in firing order.
struct ReplayReaction {
    long long step = 0;
    double time = 0.0;
    std::size_t line = 0; // of the trace
    std::vector<std::string> inputs;
    std::vector<std::string> outputs;
    std::vector<StatusStep> statuses;
    std::vector<IterationStep> iterations;
};

// A JSON Lines trace (cli.md §3) of a plan, re-run (gui.md §3 replay): every reaction's
// inputs go again through a fresh interpreter of the plan, which is pure and so reacts as
// in the recorded run; its outputs must be the trace's, or the trace is refused as not
// this plan's, with the line. The statuses of the nodes come from that interpreter, which
// is what a live run shows. Built once by load(); plain data afterwards.
class TraceReplay {
public:
    // The program must have passed the checker. A line that is not a trace object, a
    // reaction out of order, or outputs that differ from the plan's, is an error
    // "line N: ...".
    static Result<TraceReplay> load(std::shared_ptr<lang::Program> program,
                                    const std::string &text);

    const std::vector<ReplayReaction> &reactions() const { return m_reactions; }
    // The trace's last line, when it has one: "completed", "stalled", ...
    const std::string &outcome() const { return m_outcome; }

private:
    std::vector<ReplayReaction> m_reactions;
    std::string m_outcome;
};

} // namespace yalta::control
