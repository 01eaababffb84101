#include "kb/recording_source.h"

#include <algorithm>

namespace yalta::kb {

std::optional<expr::Value> RecordingSource::read(const std::string &path) const {
    bool fromSensor = false;
    std::optional<expr::Value> v = m_kb.read(path, fromSensor);
    m_readSensor = m_readSensor || fromSensor;
    bool seen = std::any_of(m_values.begin(), m_values.end(),
                            [&](const auto &entry) { return entry.first == path; });
    if (!seen)
        m_values.emplace_back(path, v.value_or(expr::Value{}));
    return v;
}

std::optional<bool> RecordingSource::holds(const std::string &relation,
                                           const std::vector<expr::Value> &args) const {
    std::optional<bool> held = m_kb.holds(relation, args);
    if (std::find(m_relations.begin(), m_relations.end(), relation) == m_relations.end())
        m_relations.push_back(relation);
    m_facts.emplace_back(factText(Fact{relation, args}), held.value_or(false));
    return held;
}

} // namespace yalta::kb
