#pragma once

#include "expr/data_source.h"
#include "kb/knowledge_base.h"

#include <string>
#include <utility>
#include <vector>

namespace yalta::kb {

// Reads through a knowledge base and remembers what was read: the inference engine learns
// a rule's read-set from it (to re-evaluate the rule only when one of those changes), and
// logs the values that made the rule true.
class RecordingSource : public expr::DataSource {
public:
    explicit RecordingSource(const KnowledgeBase &kb)
        : m_kb(kb) {}

    std::optional<expr::Value> read(const std::string &path) const override;
    std::optional<bool> holds(const std::string &relation,
                              const std::vector<expr::Value> &args) const override;

    // Each path read, once, with the value it had (null when it had none).
    const std::vector<std::pair<std::string, expr::Value>> &values() const { return m_values; }
    // Each fact asked, as text, with whether it held.
    const std::vector<std::pair<std::string, bool>> &facts() const { return m_facts; }
    // The relations asked, each once.
    const std::vector<std::string> &relations() const { return m_relations; }
    bool readSensor() const { return m_readSensor; }

private:
    const KnowledgeBase &m_kb;
    // Recording is not a change of the source the evaluator sees.
    mutable std::vector<std::pair<std::string, expr::Value>> m_values;
    mutable std::vector<std::pair<std::string, bool>> m_facts;
    mutable std::vector<std::string> m_relations;
    mutable bool m_readSensor = false;
};

} // namespace yalta::kb
