#pragma once

#include "kb/action_instance.h"
#include "kb/action_scope.h"
#include "kb/control_request.h"
#include "kb/kb_observer.h"
#include "kb/knowledge_base.h"
#include "kb/recording_source.h"
#include "kb/rule_firing.h"
#include "lang/program.h"
#include "util/result.h"

#include <map>
#include <memory>
#include <string>
#include <unordered_map>
#include <vector>

namespace yalta::kb {

// The inference engine of control.md §2 over one program and one knowledge base (both
// outlive it). It answers Qact(a, pre) and Qact(a, effet), and keeps the active rules:
// the plan-wide ones always, a class's rules while an instance of it runs. A rule is
// re-evaluated only when something it read last time changed (a path, a relation, or any
// sensor at a tick), and fires on the rising edge of its `when`. Firing applies its KB
// effects at once and returns the others to the controller as requests.
class InferenceEngine : public KbObserver {
public:
    InferenceEngine(const lang::Program &program, KnowledgeBase &kb);
    ~InferenceEngine() override;
    InferenceEngine(const InferenceEngine &) = delete;
    InferenceEngine &operator=(const InferenceEngine &) = delete;

    // Qact(a, pre): success when every precondition of a's class holds, else the first that
    // does not (its text, and why when it could not be evaluated).
    Status checkPreconditions(const ActionInstance &action) const;
    // Qcond(c): the named condition with the parameter values in force where it is asked
    // (`T` always holds); an error when it is unknown, cannot be evaluated or is no truth
    // value.
    Result<bool> checkCondition(const std::string &name, const expr::Params &params) const;
    // Qact(a, effet): the class's effects, in order. The rules see the changes at the next
    // evaluate().
    std::vector<ControlRequest> applyEffects(const ActionInstance &action);

    // The rules of a's class become active (from start) or stop being so (end, stop). A rule
    // counts as false when it becomes active: one already true fires at the next evaluate().
    void activate(const ActionInstance &action);
    void deactivate(const std::string &actionPath);
    std::size_t activeRuleCount() const { return m_rules.size(); }

    // Re-evaluates the rules that read something changed since, repeatedly while firings
    // change the knowledge base; returns what the firings ask of the controller.
    std::vector<ControlRequest> evaluate();
    // A simulation tick: sensors have new values, so the rules that read one are due too.
    std::vector<ControlRequest> tick();

    // What an active rule remembers between evaluations, for a checkpoint (control.md §6):
    // its rising edge depends on it. In activation order; action "" for a plan-wide rule.
    struct RuleMemory {
        std::string action;
        std::string rule;
        bool wasTrue = false;
        bool wasError = false;
    };
    std::vector<RuleMemory> memory() const;
    // Gives the active rules, matched in order by action and name, what they remembered;
    // refused whole when the active rules are not those of the memory.
    Status restoreMemory(const std::vector<RuleMemory> &memory);

    // How many times a rule's `when` was evaluated: the read-sets keep it to the rules due.
    std::size_t evaluationCount() const { return m_evaluations; }
    // Every firing so far, in order.
    const std::vector<RuleFiring> &firings() const { return m_firings; }

    void changed(const Change &change) override;

private:
    struct ActiveRule {
        const lang::Rule *rule = nullptr;
        std::string action;                 // "" plan-wide
        std::shared_ptr<ActionScope> scope; // shared by the rules of one instance
        bool wasTrue = false;
        bool wasError = false;
        bool dirty = false;
        bool readsSensor = false;
        std::vector<std::string> paths;
        std::vector<std::string> relations;
    };

    void
    addRule(const lang::Rule *rule, const std::string &action, std::shared_ptr<ActionScope> scope);
    void removeRule(int id);
    void markDirty(int id);
    void markAllDirty();
    void evaluateRule(int id, std::vector<ControlRequest> &requests);
    void updateReadSet(int id, ActiveRule &rule, const RecordingSource &source);
    void index(int id, const ActiveRule &rule);
    void unindex(int id, const ActiveRule &rule);

    const lang::Program &m_program;
    KnowledgeBase &m_kb;
    std::map<int, ActiveRule> m_rules; // by id: activation order
    int m_nextId = 0;
    std::vector<int> m_dirty;
    std::unordered_map<std::string, std::vector<int>> m_byPath;
    std::unordered_map<std::string, std::vector<int>> m_byRelation;
    std::vector<int> m_sensorRules;
    std::vector<RuleFiring> m_firings;
    std::size_t m_evaluations = 0;
};

} // namespace yalta::kb
