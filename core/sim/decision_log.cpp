#include "sim/decision_log.h"

namespace yalta::sim {

int DecisionLog::choose(DecisionKind kind, std::string subject, int options, double time) {
    std::size_t index = m_made.size();
    int chosen = index < m_prefix.size() ? m_prefix[index] : 0;
    if (chosen < 0 || chosen >= options)
        chosen = 0; // a prefix from another plan: keep to the options there are
    m_made.push_back({kind, std::move(subject), options, chosen, time});
    return chosen;
}

std::string describe(const Decision &decision) {
    if (decision.kind == DecisionKind::Branch)
        return "alt " + decision.subject + " -> " + std::to_string(decision.chosen + 1);
    return decision.subject + (decision.chosen == 0 ? " min" : " max");
}

} // namespace yalta::sim
