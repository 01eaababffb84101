// Random plans for `run --no-world --script` over the whole language (language.md §2-§4),
// valid by construction, and a script for each that answers some questions in every way
// the spec allows (traps redone, resumed or terminated, stops, loops that end, branches
// chosen) and leaves others unanswered or sends inputs nothing uses.

#include "gen_random.h"
#include "generated_case.h"
#include "generated_script.h"
#include "term.h"

#include <map>
#include <set>

namespace yalta::gen {

namespace {

struct ClassInfo {
    std::string name;
    char kind = 'a';
    std::vector<std::string> params;
    Term body;                                     // composite
    std::vector<std::string> locals;               // composite: "(action ...)" declarations
    std::map<std::string, std::string> localClass; // composite: local instance -> class
    std::map<std::string, std::set<std::string>> localRefs; // local instance -> data paths
};

// Where instructions are generated: the plan or a composite class body.
struct Scope {
    std::vector<std::string> params;
    std::vector<std::string> conditions;
    std::vector<std::string> *declarations = nullptr; // "(action ...)" forms
    std::vector<std::string> *syncs = nullptr;        // "(sync ...)" forms
    std::map<std::string, std::string> *instanceClass = nullptr;
    std::map<std::string, std::set<std::string>> *instanceRefs = nullptr;
    std::string instancePrefix;
    int maxComposite = 0;  // composite classes [0, maxComposite) may be used
    int compositeUses = 0; // how many more composite actions it may have
    int budget = 0;        // how many more actions it may have
    int instances = 0;
    int alts = 0;
    int syncCount = 0;
};

class ScriptedGenerator {
public:
    explicit ScriptedGenerator(std::uint64_t seed)
        : m_rng(seed) {}

    GeneratedCase generate(std::uint64_t seed) {
        declareBasics();
        int composites = m_rng.range(0, 3);
        for (int k = 0; k < composites; ++k)
            makeComposite(k);
        Scope plan;
        if (m_rng.chance(40))
            m_planParams = {{"n", std::to_string(m_rng.range(0, 3))}};
        if (m_rng.chance(25))
            m_planParams.push_back({"src", "*v" + std::to_string(m_rng.range(0, 3))});
        for (const auto &[name, _] : m_planParams)
            plan.params.push_back(name);
        plan.conditions = m_globalConditions;
        plan.declarations = &m_planActions;
        plan.syncs = &m_planSyncs;
        plan.instanceClass = &m_planInstanceClass;
        plan.instanceRefs = &m_planRefs;
        plan.instancePrefix = "a";
        plan.maxComposite = composites;
        plan.compositeUses = m_rng.range(0, 2);
        plan.budget = m_rng.range(2, 14);
        Term root = genSeq(plan, 0, m_rng.range(1, 4));

        GeneratedCase c;
        c.seed = seed;
        c.kind = CaseKind::Scripted;
        c.plan = planText(root);
        expand(root, "", m_planInstanceClass, m_planRefs);
        ScriptFacts facts{m_order, m_kinds, m_alts, m_conditionsUsed, m_events};
        c.script = scriptFor(facts, m_rng);
        c.kinds = m_kinds;
        c.arity = m_arity;
        c.dataRefs = m_refs;
        return c;
    }

private:
    void declareBasics() {
        auto basic = [this](std::string name, char kind, std::vector<std::string> params) {
            ClassInfo info;
            info.name = std::move(name);
            info.kind = kind;
            info.params = std::move(params);
            m_classes.push_back(std::move(info));
        };
        basic("step", 'a', {});
        basic("move", 'a', {"who", "n"});
        basic("slow", 'a', {"n"});
        basic("watch", 'c', {"what"});
        basic("idle", 'c', {});
        int conditions = m_rng.range(1, 3);
        for (int i = 0; i < conditions; ++i) {
            std::string name = "c" + std::to_string(i);
            m_globalConditions.push_back(name);
            m_conditionDecls.push_back(
                "(condition " + name + " "
                + (m_rng.chance(50) ? "(< *v" + std::to_string(i) + " 3)" : "(= 1 1)") + ")");
        }
    }

    std::vector<const ClassInfo *> classesOfKind(char kind, int maxComposite) const {
        std::vector<const ClassInfo *> out;
        int composite = 0;
        for (const ClassInfo &c : m_classes) {
            if (c.kind != kind)
                continue;
            if (kind == 'm' && composite++ >= maxComposite)
                break;
            out.push_back(&c);
        }
        return out;
    }

    // A composite class: params p (and q), local instances, its own conditions on p, a
    // body that may use the composites declared before it and a sync graph of its own.
    void makeComposite(int k) {
        ClassInfo info;
        info.name = "cm" + std::to_string(k);
        info.kind = 'm';
        info.params = {"p"};
        if (m_rng.chance(40))
            info.params.push_back("q");
        std::string cond = "k" + std::to_string(k);
        m_conditionDecls.push_back("(condition " + cond + " (> p 0))");
        Scope scope;
        scope.params = info.params;
        scope.conditions = m_globalConditions;
        scope.conditions.push_back(cond);
        scope.declarations = &info.locals;
        std::vector<std::string> syncs;
        scope.syncs = &syncs;
        scope.instanceClass = &info.localClass;
        scope.instanceRefs = &info.localRefs;
        scope.instancePrefix = "l";
        scope.maxComposite = k;
        scope.compositeUses = 1;
        scope.budget = m_rng.range(1, 4);
        info.body = genSeq(scope, 1, m_rng.range(1, 2));
        for (const std::string &s : syncs)
            info.locals.push_back(s);
        m_classes.push_back(std::move(info));
    }

    std::string expr(const Scope &scope) {
        switch (m_rng.range(0, 6)) {
        case 0:
            return std::to_string(m_rng.range(-1, 5));
        case 1:
            return m_rng.chance(50) ? "\"bras1\"" : "\"left\"";
        case 2:
        case 3:
            if (!scope.params.empty())
                return m_rng.pick(scope.params);
            return "2";
        case 4:
            return "*v" + std::to_string(m_rng.range(0, 3));
        case 5:
            return "(+ " + (scope.params.empty() ? "1" : m_rng.pick(scope.params)) + " 1)";
        default:
            return "(/ 6 *v" + std::to_string(m_rng.range(0, 3)) + ")";
        }
    }

    // An action instance of a random class; `waits`: not a continuous one (it reduces at
    // once, and a loop body must wait for something).
    Term act(Scope &scope, bool waits = false) {
        char kind = 'a';
        int r = m_rng.range(1, 100);
        if (r > 80 && scope.maxComposite > 0 && scope.compositeUses > 0) {
            kind = 'm';
            --scope.compositeUses;
        } else if (r > 65 && !waits)
            kind = 'c';
        std::vector<const ClassInfo *> classes = classesOfKind(kind, scope.maxComposite);
        const ClassInfo &cls = *m_rng.pick(classes);
        std::string name = scope.instancePrefix + std::to_string(scope.instances++);
        std::string decl = "(action " + name + " " + cls.name;
        std::set<std::string> &refs = (*scope.instanceRefs)[name];
        for (const std::string &p : cls.params) {
            std::string e = expr(scope);
            for (std::size_t at = e.find("*v"); at != std::string::npos; at = e.find("*v", at + 1))
                refs.insert(e.substr(at + 1, 2));
            decl += " (" + p + " " + e + ")";
        }
        scope.declarations->push_back(decl + ")");
        (*scope.instanceClass)[name] = cls.name;
        Term t;
        t.kind = Term::Kind::Act;
        t.name = name;
        t.actType = kind == 'a' ? "ActAtom" : kind == 'c' ? "ActCont" : "ActComp";
        return t;
    }

    Term genSeq(Scope &scope, int depth, int length) {
        std::vector<Term> instructions;
        for (int i = 0; i < length; ++i)
            instructions.push_back(genInstruction(scope, depth));
        return Term::seq(std::move(instructions));
    }

    // A body that waits for something: its first instruction is an action.
    Term genLoopBody(Scope &scope, int depth) {
        Term body = genSeq(scope, depth, m_rng.range(0, 2));
        --scope.budget;
        body.children.insert(body.children.begin(), act(scope, true));
        return body;
    }

    Term genInstruction(Scope &scope, int depth) {
        Term t;
        if (scope.budget <= 0)
            return t; // nothing
        int r = depth >= 2 ? 0 : m_rng.range(0, 99);
        if (r < 40) {
            --scope.budget;
            return act(scope);
        }
        if (r < 55)
            return par(scope, depth);
        if (r < 66) {
            t.kind = Term::Kind::Cond;
            int branches = m_rng.range(1, 3);
            for (int i = 0; i < branches; ++i) {
                bool last = i == branches - 1;
                t.guards.push_back(last && m_rng.chance(50) ? "T" : m_rng.pick(scope.conditions));
                t.children.push_back(genSeq(scope, depth + 1, m_rng.range(1, 2)));
            }
            return t;
        }
        if (r < 74) {
            t.kind = Term::Kind::Tq;
            t.guards.push_back(m_rng.pick(scope.conditions));
            t.children.push_back(genLoopBody(scope, depth));
            return t;
        }
        if (r < 84) {
            t.kind = Term::Kind::Alt;
            t.name = std::to_string(++scope.alts);
            int branches = m_rng.range(2, 3);
            for (int i = 0; i < branches; ++i)
                t.children.push_back(genSeq(scope, depth + 1, m_rng.range(1, 2)));
            return t;
        }
        if (r < 92) {
            t.kind = Term::Kind::React;
            t.name = "e" + std::to_string(m_rng.range(0, 2));
            m_events.insert(t.name);
            return t;
        }
        if (r < 96)
            return genSeq(scope, depth + 1, m_rng.range(1, 2)); // nested: fmt flattens it
        return t;                                               // nothing
    }

    Term par(Scope &scope, int depth) {
        Term t;
        t.kind = Term::Kind::Par;
        int branches = m_rng.range(2, 3);
        for (int i = 0; i < branches; ++i)
            t.children.push_back(genSeq(scope, depth + 1, m_rng.range(1, 3)));
        t.name = "none";
        if (m_rng.chance(60)) {
            std::string rules = syncRules(t);
            if (!rules.empty()) {
                std::string name = "G" + std::to_string(scope.syncCount++);
                scope.syncs->push_back("(sync " + name + rules + ")");
                t.name = name;
            }
        }
        return t;
    }

    // Rules that cannot deadlock (language.md §5): `before a b` only from a vertex earlier
    // in its branch's term order than b in its own; `with` only between vertices of the
    // same rank that always run, in different branches. Every edge then goes to a higher
    // rank, so the graph of groups has no cycle.
    std::string syncRules(const Term &par) {
        std::vector<std::vector<Vertex>> vertices;
        for (const Term &b : par.children)
            vertices.push_back(verticesOf(b));
        std::string rules;
        int count = m_rng.range(1, 3);
        std::set<std::string> seen;
        for (int n = 0; n < count * 3 && static_cast<int>(seen.size()) < count; ++n) {
            int b1 = m_rng.range(0, static_cast<int>(vertices.size()) - 1);
            int b2 = m_rng.range(0, static_cast<int>(vertices.size()) - 1);
            if (b1 == b2 || vertices[b1].empty() || vertices[b2].empty())
                continue;
            int i = m_rng.range(0, static_cast<int>(vertices[b1].size()) - 1);
            int j = m_rng.range(0, static_cast<int>(vertices[b2].size()) - 1);
            const Vertex &a = vertices[b1][i];
            const Vertex &b = vertices[b2][j];
            std::string rule;
            if (i == j && a.direct && b.direct && m_rng.chance(50))
                rule = "(with " + a.instance + " " + b.instance + ")";
            else if (i < j)
                rule = "(before " + a.instance + " " + b.instance + ")";
            else
                continue;
            if (seen.insert(rule).second)
                rules += " " + rule;
        }
        return rules;
    }

    std::string planText(const Term &root) {
        std::string text = "(yalta 1)\n";
        for (const std::string &e : m_events)
            text += "(event " + e + " \"event " + e + "\")\n";
        text += "(event unused \"nobody waits for it\")\n";
        for (const std::string &c : m_conditionDecls)
            text += c + "\n";
        for (const ClassInfo &c : m_classes) {
            text += "(class " + c.name + " (kind "
                    + (c.kind == 'a'   ? "atomic"
                       : c.kind == 'c' ? "continuous"
                                       : "composite")
                    + ")";
            if (!c.params.empty()) {
                text += " (params";
                for (const std::string &p : c.params)
                    text += " " + p;
                text += ")";
            }
            if (c.name == "slow")
                text += " (duration 1 3)";
            for (const std::string &l : c.locals)
                text += "\n  " + l;
            if (c.kind == 'm')
                text += "\n  (body " + termText(c.body) + ")";
            text += ")\n";
        }
        for (const std::string &a : m_planActions)
            text += a + "\n";
        for (const std::string &s : m_planSyncs)
            text += s + "\n";
        text += "(plan generated (params";
        for (const auto &[name, value] : m_planParams)
            text += " (" + name + " " + value + ")";
        text += ")\n  " + termText(root) + ")\n";
        return text;
    }

    const ClassInfo &classNamed(const std::string &name) const {
        for (const ClassInfo &c : m_classes)
            if (c.name == name)
                return c;
        return m_classes.front();
    }

    // Every run-time name under a term: instance paths and alternatives, composite
    // bodies expanded under their instance's path.
    void expand(const Term &t,
                const std::string &prefix,
                const std::map<std::string, std::string> &instanceClass,
                const std::map<std::string, std::set<std::string>> &instanceRefs) {
        if (t.kind == Term::Kind::Act) {
            const ClassInfo &cls = classNamed(instanceClass.at(t.name));
            std::string path = prefix + t.name;
            m_kinds[path] = cls.kind;
            m_arity[path] = static_cast<int>(cls.params.size());
            m_refs[path] = instanceRefs.at(t.name);
            m_order.push_back(path);
            if (cls.kind == 'm')
                expand(cls.body, path + ".", cls.localClass, cls.localRefs);
            return;
        }
        if (t.kind == Term::Kind::Alt)
            m_alts.push_back({prefix + t.name, static_cast<int>(t.children.size())});
        for (const std::string &g : t.guards)
            if (g != "T")
                m_conditionsUsed.insert(g);
        for (const Term &c : t.children)
            expand(c, prefix, instanceClass, instanceRefs);
    }

    Random m_rng;
    std::vector<ClassInfo> m_classes;
    std::vector<std::string> m_globalConditions;
    std::vector<std::string> m_conditionDecls;
    std::set<std::string> m_events;
    std::vector<std::string> m_planActions;
    std::vector<std::string> m_planSyncs;
    std::map<std::string, std::string> m_planInstanceClass;
    std::vector<std::pair<std::string, std::string>> m_planParams;
    std::map<std::string, std::set<std::string>> m_planRefs;
    std::map<std::string, char> m_kinds;
    std::map<std::string, int> m_arity;
    std::map<std::string, std::set<std::string>> m_refs;
    std::vector<std::string> m_order;
    std::vector<std::pair<std::string, int>> m_alts;
    std::set<std::string> m_conditionsUsed;
};

} // namespace

GeneratedCase generateScripted(std::uint64_t seed) {
    return ScriptedGenerator(seed).generate(seed);
}

} // namespace yalta::gen
