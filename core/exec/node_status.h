#pragma once

#include "exec/signal.h"

#include <optional>
#include <string>
#include <string_view>

namespace yalta::exec {

// What a node of the original plan is doing (semantics.md §7).
enum class NodeStatus { Pending, Delayed, Checking, Armed, Running, Trapped, Done, Skipped };

const char *statusName(NodeStatus status);
std::optional<NodeStatus> statusFromName(std::string_view name);

// What the interpreter reports as it rewrites the plan: the trace writer and the monitor
// listen to it. Calls come from inside react(), in firing order.
class InterpreterObserver {
public:
    virtual ~InterpreterObserver() = default;
    virtual void statusChanged(const std::string &nodeId, NodeStatus status) = 0;
    virtual void loopIteration(const std::string &nodeId, int iteration) {
        (void)nodeId, (void)iteration;
    }
    virtual void signalEmitted(const Signal &signal) { (void)signal; }
};

} // namespace yalta::exec
