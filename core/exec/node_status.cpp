#include "exec/node_status.h"

namespace yalta::exec {

const char *statusName(NodeStatus status) {
    switch (status) {
    case NodeStatus::Pending:
        return "pending";
    case NodeStatus::Delayed:
        return "delayed";
    case NodeStatus::Checking:
        return "checking";
    case NodeStatus::Armed:
        return "armed";
    case NodeStatus::Running:
        return "running";
    case NodeStatus::Trapped:
        return "trapped";
    case NodeStatus::Done:
        return "done";
    case NodeStatus::Skipped:
        return "skipped";
    }
    return "?";
}

std::optional<NodeStatus> statusFromName(std::string_view name) {
    for (int s = 0; s <= static_cast<int>(NodeStatus::Skipped); ++s)
        if (name == statusName(static_cast<NodeStatus>(s)))
            return static_cast<NodeStatus>(s);
    return std::nullopt;
}

} // namespace yalta::exec
