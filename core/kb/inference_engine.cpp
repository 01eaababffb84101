#include "kb/inference_engine.h"

#include "kb/effect_applier.h"
#include "kb/recording_source.h"
#include "lang/printer.h"

#include <algorithm>

namespace yalta::kb {

namespace {

// Firings that keep changing what other rules read would never settle: after this many
// rounds in one evaluate() the engine stops and raises an alarm instead of looping.
constexpr int kMaxRounds = 100;

void erase(std::vector<int> &ids, int id) {
    ids.erase(std::remove(ids.begin(), ids.end(), id), ids.end());
}

// The relation of a fact's text, "(holds ...)" → "holds".
std::string relationOf(const std::string &factText) {
    std::size_t end = factText.find_first_of(" )", 1);
    return factText.substr(1, end == std::string::npos ? std::string::npos : end - 1);
}

} // namespace

InferenceEngine::InferenceEngine(const lang::Program &program, KnowledgeBase &kb)
    : m_program(program)
    , m_kb(kb) {
    auto planScope = std::make_shared<ActionScope>();
    if (program.plan)
        for (const lang::Binding &param : program.plan->params)
            planScope->bindExpr(param.name.text, &param.value);
    for (const lang::Rule &rule : program.rules)
        addRule(&rule, "", planScope);
    m_kb.addObserver(this);
}

InferenceEngine::~InferenceEngine() {
    m_kb.removeObserver(this);
}

Status InferenceEngine::checkPreconditions(const ActionInstance &action) const {
    const lang::ClassDecl *c = m_program.findClass(action.className);
    if (!c)
        return Status::failure("unknown class '" + action.className + "'");
    ActionScope scope(action.params);
    for (const lang::Expr &pre : c->pre) {
        Result<expr::Value> v = scope.evaluate(pre, m_kb);
        if (!v)
            return Status::failure("precondition " + lang::printExpr(pre)
                                   + " cannot be evaluated: " + v.error());
        const bool *truth = std::get_if<bool>(&v.value());
        if (!truth)
            return Status::failure("precondition " + lang::printExpr(pre)
                                   + " is not a truth value: " + expr::valueText(v.value()));
        if (!*truth)
            return Status::failure("precondition " + lang::printExpr(pre) + " does not hold");
    }
    return succeeded();
}

Result<bool> InferenceEngine::checkCondition(const std::string &name,
                                             const expr::Params &params) const {
    if (name == "T")
        return Result<bool>::success(true);
    auto c = std::find_if(m_program.conditions.begin(), m_program.conditions.end(),
                          [&](const lang::ConditionDecl &d) { return d.name.text == name; });
    if (c == m_program.conditions.end())
        return Result<bool>::failure("unknown condition '" + name + "'");
    Result<expr::Value> v = ActionScope(params).evaluate(c->expr, m_kb);
    if (!v)
        return Result<bool>::failure("condition " + name + " cannot be evaluated: " + v.error());
    if (const bool *truth = std::get_if<bool>(&v.value()))
        return Result<bool>::success(*truth);
    return Result<bool>::failure("condition " + name
                                 + " is not a truth value: " + expr::valueText(v.value()));
}

std::vector<ControlRequest> InferenceEngine::applyEffects(const ActionInstance &action) {
    std::vector<ControlRequest> requests;
    const lang::ClassDecl *c = m_program.findClass(action.className);
    if (!c) {
        requests.push_back(
            {RequestKind::Alarm, action.path, "", "unknown class '" + action.className + "'"});
        return requests;
    }
    ActionScope scope(action.params);
    for (const lang::Effect &effect : c->effects)
        applyEffect(effect, scope, m_kb, action.path, "", requests);
    return requests;
}

void InferenceEngine::activate(const ActionInstance &action) {
    deactivate(action.path);
    const lang::ClassDecl *c = m_program.findClass(action.className);
    if (!c || c->rules.empty())
        return;
    auto scope = std::make_shared<ActionScope>(action.params);
    for (const lang::Rule &rule : c->rules)
        addRule(&rule, action.path, scope);
}

std::vector<InferenceEngine::RuleMemory> InferenceEngine::memory() const {
    std::vector<RuleMemory> out;
    for (const auto &[id, rule] : m_rules)
        out.push_back({rule.action, rule.rule->name.text, rule.wasTrue, rule.wasError});
    return out;
}

Status InferenceEngine::restoreMemory(const std::vector<RuleMemory> &memory) {
    if (memory.size() != m_rules.size())
        return Status::failure("the checkpoint remembers " + std::to_string(memory.size())
                               + " active rules, the run has " + std::to_string(m_rules.size()));
    auto it = m_rules.begin();
    for (const RuleMemory &m : memory) {
        if (it->second.action != m.action || it->second.rule->name.text != m.rule)
            return Status::failure("the checkpoint remembers rule " + m.rule + " of '" + m.action
                                   + "' where the run has rule " + it->second.rule->name.text
                                   + " of '" + it->second.action + "'");
        ++it;
    }
    it = m_rules.begin();
    for (const RuleMemory &m : memory) {
        it->second.wasTrue = m.wasTrue;
        it->second.wasError = m.wasError;
        ++it;
    }
    return succeeded();
}

void InferenceEngine::deactivate(const std::string &actionPath) {
    std::vector<int> ids;
    for (const auto &[id, rule] : m_rules)
        if (rule.action == actionPath && !actionPath.empty())
            ids.push_back(id);
    for (int id : ids)
        removeRule(id);
}

void InferenceEngine::addRule(const lang::Rule *rule,
                              const std::string &action,
                              std::shared_ptr<ActionScope> scope) {
    int id = m_nextId++;
    ActiveRule &active = m_rules[id];
    active.rule = rule;
    active.action = action;
    active.scope = std::move(scope);
    markDirty(id);
}

void InferenceEngine::removeRule(int id) {
    auto it = m_rules.find(id);
    unindex(id, it->second);
    m_rules.erase(it);
    erase(m_dirty, id);
}

void InferenceEngine::markDirty(int id) {
    ActiveRule &rule = m_rules.at(id);
    if (!rule.dirty) {
        rule.dirty = true;
        m_dirty.push_back(id);
    }
}

void InferenceEngine::markAllDirty() {
    for (auto &entry : m_rules)
        markDirty(entry.first);
}

void InferenceEngine::changed(const Change &change) {
    switch (change.kind) {
    case ChangeKind::SetValue: {
        auto it = m_byPath.find(change.subject);
        if (it != m_byPath.end())
            for (int id : it->second)
                markDirty(id);
        return;
    }
    case ChangeKind::AddFact:
    case ChangeKind::DelFact: {
        auto it = m_byRelation.find(relationOf(change.subject));
        if (it != m_byRelation.end())
            for (int id : it->second)
                markDirty(id);
        return;
    }
    default:
        // Classes, objects and containment change rarely and change what many paths mean
        // (an inherited default, a sensor of a new object): every rule is due.
        markAllDirty();
        return;
    }
}

std::vector<ControlRequest> InferenceEngine::tick() {
    for (int id : m_sensorRules)
        markDirty(id);
    return evaluate();
}

std::vector<ControlRequest> InferenceEngine::evaluate() {
    std::vector<ControlRequest> requests;
    for (int round = 0; !m_dirty.empty(); ++round) {
        if (round == kMaxRounds) {
            requests.push_back({RequestKind::Alarm, "", "",
                                "rules keep firing each other: evaluation stopped after "
                                    + std::to_string(kMaxRounds) + " rounds"});
            for (int id : m_dirty)
                m_rules.at(id).dirty = false;
            m_dirty.clear();
            break;
        }
        std::vector<int> due;
        due.swap(m_dirty);
        std::sort(due.begin(), due.end());
        for (int id : due) {
            // A firing may have deactivated a rule due later in this round.
            auto it = m_rules.find(id);
            if (it != m_rules.end() && it->second.dirty) {
                it->second.dirty = false;
                evaluateRule(id, requests);
            }
        }
    }
    return requests;
}

void InferenceEngine::evaluateRule(int id, std::vector<ControlRequest> &requests) {
    ActiveRule &rule = m_rules.at(id);
    ++m_evaluations;
    RecordingSource source(m_kb);
    Result<expr::Value> v = rule.scope->evaluate(rule.rule->when, source);

    updateReadSet(id, rule, source);

    const bool *truth = v ? std::get_if<bool>(&v.value()) : nullptr;
    bool error = !truth;
    if (error && !rule.wasError) {
        std::string why =
            v ? "'when' is not a truth value: " + expr::valueText(v.value()) : v.error();
        requests.push_back({RequestKind::Alarm, rule.action, rule.rule->name.text,
                            "rule " + rule.rule->name.text + " cannot be evaluated: " + why});
    }
    rule.wasError = error;
    bool nowTrue = truth && *truth;
    bool rising = nowTrue && !rule.wasTrue;
    rule.wasTrue = nowTrue;
    if (!rising)
        return;

    m_firings.push_back(RuleFiring{m_kb.time(), rule.rule->name.text, rule.action, source.values(),
                                   source.facts()});
    // The effects only change the KB, which marks rules due: no rule is added or removed
    // meanwhile, so `rule` stays valid.
    for (const lang::Effect &effect : rule.rule->then)
        applyEffect(effect, *rule.scope, m_kb, rule.action, rule.rule->name.text, requests);
}

// Re-indexes the rule when this evaluation read other paths, relations or sensors than the
// last one (a branch of `and`/`or` not taken, an `attr` of another object).
void InferenceEngine::updateReadSet(int id, ActiveRule &rule, const RecordingSource &source) {
    bool samePaths =
        source.values().size() == rule.paths.size()
        && std::equal(rule.paths.begin(), rule.paths.end(), source.values().begin(),
                      [](const std::string &p, const auto &entry) { return p == entry.first; });
    if (samePaths && source.relations() == rule.relations
        && source.readSensor() == rule.readsSensor)
        return;
    unindex(id, rule);
    rule.paths.clear();
    for (const auto &entry : source.values())
        rule.paths.push_back(entry.first);
    rule.relations = source.relations();
    rule.readsSensor = source.readSensor();
    index(id, rule);
}

void InferenceEngine::index(int id, const ActiveRule &rule) {
    for (const std::string &path : rule.paths)
        m_byPath[path].push_back(id);
    for (const std::string &relation : rule.relations)
        m_byRelation[relation].push_back(id);
    if (rule.readsSensor)
        m_sensorRules.push_back(id);
}

void InferenceEngine::unindex(int id, const ActiveRule &rule) {
    for (const std::string &path : rule.paths) {
        auto it = m_byPath.find(path);
        erase(it->second, id);
        if (it->second.empty())
            m_byPath.erase(it);
    }
    for (const std::string &relation : rule.relations) {
        auto it = m_byRelation.find(relation);
        erase(it->second, id);
        if (it->second.empty())
            m_byRelation.erase(it);
    }
    if (rule.readsSensor)
        erase(m_sensorRules, id);
}

} // namespace yalta::kb
