#include "sim/timeline.h"

namespace yalta::sim {

Timeline::Timeline(kb::KnowledgeBase &kb)
    : m_kb(kb) {
    for (const auto &[key, fact] : kb.facts())
        factBecameTrue(fact, kb.time());
    m_kb.addObserver(this);
}

Timeline::~Timeline() {
    m_kb.removeObserver(this);
}

void Timeline::actionStarted(const std::string &path, double time) {
    m_open[path] = m_actions.size();
    m_actions.push_back({path, time, time, false});
}

void Timeline::actionEnded(const std::string &path, double time) {
    auto it = m_open.find(path);
    if (it == m_open.end())
        return;
    ActionInterval &interval = m_actions[it->second];
    interval.end = time;
    interval.ended = true;
    m_open.erase(it);
}

void Timeline::factBecameTrue(const kb::Fact &fact, double time) {
    std::string text = kb::factText(fact);
    if (!m_factIndex.count(text)) {
        m_factIndex[text] = m_facts.size();
        m_facts.push_back({fact, {}});
    }
    m_trueSince.emplace(text, time);
}

void Timeline::changed(const kb::Change &change) {
    if (change.kind == kb::ChangeKind::AddFact) {
        // The change names the fact by its text only: find the fact itself in the store
        // (it holds now), for its arguments' types.
        for (const auto &[key, fact] : m_kb.facts())
            if (kb::factText(fact) == change.subject) {
                factBecameTrue(fact, change.time);
                return;
            }
    } else if (change.kind == kb::ChangeKind::DelFact) {
        auto open = m_trueSince.find(change.subject);
        if (open == m_trueSince.end())
            return;
        m_facts[m_factIndex[change.subject]].spans.push_back({open->second, change.time});
        m_trueSince.erase(open);
    }
}

void Timeline::finish(double endTime, SimulationResult &into) {
    for (auto &[path, index] : m_open)
        m_actions[index].end = endTime;
    m_open.clear();
    for (auto &[text, since] : m_trueSince)
        m_facts[m_factIndex[text]].spans.push_back({since, endTime});
    m_trueSince.clear();
    into.actions = std::move(m_actions);
    into.facts = std::move(m_facts);
    into.failures = std::move(m_failures);
}

} // namespace yalta::sim
