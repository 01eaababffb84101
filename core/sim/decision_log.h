#pragma once

#include <string>
#include <vector>

namespace yalta::sim {

enum class DecisionKind {
    Branch,   // which branch an alternative takes (options: its branches)
    Duration, // whether an action takes its minimum (0) or its maximum (1)
};

struct Decision {
    DecisionKind kind = DecisionKind::Branch;
    std::string subject; // the alternative's name, or the action's instance path
    int options = 1;
    int chosen = 0; // from 0
    double time = 0.0;
};

// The choices one simulated execution makes, in the order it makes them. The explorer
// replays a prefix of an earlier execution's choices and lets the rest take option 0:
// since a run is deterministic given its choices, the same prefix leads to the same
// state, which is what lets it skip every execution that shares a failing prefix.
class DecisionLog {
public:
    DecisionLog() = default;
    explicit DecisionLog(std::vector<int> prefix)
        : m_prefix(std::move(prefix)) {}

    int choose(DecisionKind kind, std::string subject, int options, double time);
    const std::vector<Decision> &made() const { return m_made; }

private:
    std::vector<int> m_prefix;
    std::vector<Decision> m_made;
};

// "alt 1 -> 2", "cm.go max": one decision as people read it.
std::string describe(const Decision &decision);

} // namespace yalta::sim
