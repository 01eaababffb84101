// Random plans for the embedded world (resources/default.world.json: the arms bras1 and
// bras2, the connectors male and femelle), in the manner of plans/connecteurs.yalta: each
// arm's branch fetches, waits, tracks, chooses; rules raise alarms, stop an action, end a
// tracking or interrupt the plan; a grasp out of reach fails on the robot and traps.

#include "gen_random.h"
#include "generated_case.h"
#include "term.h"

namespace yalta::gen {

namespace {

const char *kWorldDeclarations = R"((yalta 1)
(relation busy 1)
(relation free 1)
(relation present 1)
(relation can_grasp 2)
(relation holds 2)
(relation held 1)
(relation done 1)
(event go "the operator says go")
(condition tient1 (holds "bras1" "male"))
(condition tient2 (holds "bras2" "femelle"))
(condition libre (free "bras1"))
(class aller (kind atomic) (params effecteur ou) (duration 0.5 20)
  (primitive move (effector effecteur) (target ou))
  (pre (not (busy effecteur)))
  (rule securite
    (when (and (< (attr effecteur "min_clearance") 0.05) (> (dist effecteur ou) 0.05)))
    (then (alarm "aller: distance de securite") (stop))))
(class prendre (kind atomic) (params effecteur quoi) (duration 0 5)
  (primitive grasp (effector effecteur) (object quoi))
  (pre (free effecteur) (present quoi) (can_grasp effecteur quoi))
  (effects (add (holds effecteur quoi)) (del (free effecteur)) (add (held quoi))))
(class lacher (kind atomic) (params effecteur quoi) (duration 0 2)
  (primitive release (effector effecteur))
  (effects (del (holds effecteur quoi)) (add (free effecteur)) (del (held quoi))))
(class attendre (kind atomic) (params n) (duration 0.2 0.6)
  (rule vu (when (held "male")) (then (alarm "le male est tenu"))))
(class confirmer (kind atomic) (params n) (duration 0.1 0.3) (mode semi))
(class suivre (kind continuous) (params effecteur objet)
  (primitive track (effector effecteur) (object objet))
  (rule assez (when (held "femelle")) (then (end))))
(class chercher (kind composite) (params effecteur objet)
  (action aller_objet aller (effecteur effecteur) (ou (attr objet "position")))
  (action prendre_objet prendre (effecteur effecteur) (quoi objet))
  (body (seq (act ActAtom aller_objet) (act ActAtom prendre_objet))))
)";

struct Arm {
    std::string name;
    std::string object;
};

class WorldGenerator {
public:
    explicit WorldGenerator(std::uint64_t seed)
        : m_rng(seed) {}

    GeneratedCase generate(std::uint64_t seed) {
        GeneratedCase c;
        c.seed = seed;
        c.kind = CaseKind::World;
        std::vector<Arm> arms = {{"bras1", "male"}, {"bras2", "femelle"}};
        std::vector<Term> branches;
        for (const Arm &arm : arms)
            branches.push_back(branch(arm));
        Term root;
        if (m_rng.chance(75)) {
            Term par;
            par.kind = Term::Kind::Par;
            par.name = "none";
            par.children = branches;
            if (m_rng.chance(50) && !m_waits[0].empty() && !m_waits[1].empty()) {
                m_decls.push_back("(sync G (with " + m_waits[0].front() + " " + m_waits[1].front()
                                  + "))");
                par.name = "G";
            }
            root = Term::seq({par});
        } else {
            root = branches[0];
            for (Term &t : branches[1].children)
                root.children.push_back(t);
        }
        if (m_rng.chance(30))
            root.children.push_back(wait());
        c.plan = kWorldDeclarations;
        for (const std::string &r : m_rules)
            c.plan += r + "\n";
        for (const std::string &d : m_decls)
            c.plan += d + "\n";
        c.plan += "(plan monde (params) " + termText(root) + ")\n";
        c.script = script();
        c.kinds = m_kinds;
        return c;
    }

private:
    Term instance(const std::string &cls, const std::string &params, char kind) {
        std::string name = "x" + std::to_string(m_count++);
        m_decls.push_back("(action " + name + " " + cls + params + ")");
        Term t;
        t.kind = Term::Kind::Act;
        t.name = name;
        t.actType = kind == 'a' ? "ActAtom" : kind == 'c' ? "ActCont" : "ActComp";
        m_kinds[name] = kind;
        if (kind == 'm') {
            m_kinds[name + ".aller_objet"] = 'a';
            m_kinds[name + ".prendre_objet"] = 'a';
        }
        return t;
    }

    Term wait() {
        return instance("attendre", " (n " + std::to_string(m_rng.range(1, 3)) + ")", 'a');
    }

    std::string target() {
        static const std::vector<std::string> targets = {"(vec 0.4 0 0.3)", "(vec 0.3 -0.2 0.3)",
                                                         "(vec 0.3 0.2 0.35)", "(vec 0.2 0 0.4)"};
        return m_rng.pick(targets);
    }

    // One arm's work: fetch its connector (directly or through the composite), wait,
    // track, choose, or try a grasp far from the object (the robot fails it).
    Term branch(const Arm &arm) {
        std::vector<Term> steps;
        int n = m_rng.range(1, 3);
        std::string effector = " (effecteur \"" + arm.name + "\")";
        std::string object = "\"" + arm.object + "\"";
        int index = arm.name == "bras1" ? 0 : 1;
        for (int i = 0; i < n; ++i) {
            switch (m_rng.range(0, 9)) {
            case 0:
            case 1:
                steps.push_back(
                    instance("aller", effector + " (ou *" + arm.object + ".position)", 'a'));
                steps.push_back(instance("prendre", effector + " (quoi " + object + ")", 'a'));
                break;
            case 2:
                steps.push_back(instance("chercher", effector + " (objet " + object + ")", 'm'));
                break;
            case 3:
                steps.push_back(instance("aller", effector + " (ou " + target() + ")", 'a'));
                break;
            case 4: {
                Term w = wait();
                m_waits[index].push_back(w.name);
                steps.push_back(w);
                break;
            }
            case 5:
                steps.push_back(instance("suivre", effector + " (objet " + object + ")", 'c'));
                break;
            case 6: { // a grasp from wherever the arm is: may fail on the robot
                steps.push_back(instance("prendre", effector + " (quoi " + object + ")", 'a'));
                break;
            }
            case 7: {
                Term cond;
                cond.kind = Term::Kind::Cond;
                cond.guards = {index == 0 ? "tient1" : "tient2", "T"};
                cond.children = {
                    Term::seq({instance("lacher", effector + " (quoi " + object + ")", 'a')}),
                    Term::seq({wait()})};
                steps.push_back(cond);
                break;
            }
            case 8: {
                Term alt;
                alt.kind = Term::Kind::Alt;
                alt.name = std::to_string(++m_alts);
                alt.children = {
                    Term::seq({instance("aller", effector + " (ou " + target() + ")", 'a')}),
                    Term::seq({instance("confirmer", " (n 1)", 'a')})};
                m_altNames.push_back(alt.name);
                steps.push_back(alt);
                break;
            }
            default: {
                Term react;
                react.kind = Term::Kind::React;
                react.name = "go";
                m_event = true;
                steps.push_back(react);
                break;
            }
            }
        }
        if (m_rng.chance(20))
            m_rules.push_back(
                "(rule r" + std::to_string(m_rules.size()) + " (when (holds \"" + arm.name + "\" \""
                + arm.object + "\")) (then "
                + (m_rng.chance(40) ? "(interrupt)" : "(add (done \"" + arm.name + "\"))") + "))");
        return Term::seq(std::move(steps));
    }

    std::string script() {
        std::string s;
        for (const std::string &alt : m_altNames)
            s += "on Qalt(" + alt + ") after 0.5 send Ralt(" + alt + ", "
                 + std::to_string(m_rng.range(1, 2)) + ")\n";
        if (m_event && m_rng.chance(80))
            s += "at " + std::to_string(m_rng.range(1, 6)) + " send Revent(go)\n";
        if (m_rng.chance(80))
            s += "on Qconfirm(*) after 0.3 send Rconfirm($1)\n";
        if (m_rng.chance(60))
            s += "on Qalarm(*, pre) after 1 send Ract($1, terminate) times 3\n";
        if (m_rng.chance(60))
            s += "on Qalarm(*, interrupt) after 0.5 send Ract($1, "
                 + std::string(m_rng.chance(50) ? "back" : "redo") + ") times 3\n";
        if (m_rng.chance(50) && m_count > 0)
            s += "at " + std::to_string(m_rng.range(1, 4)) + " send Ract(x"
                 + std::to_string(m_rng.range(0, m_count - 1)) + ", stop)\n";
        if (m_rng.chance(15))
            s += "at 2 send Revent(go), Ralt(77, 1)\n";
        return s;
    }

    Random m_rng;
    std::vector<std::string> m_decls;
    std::vector<std::string> m_rules;
    std::map<std::string, char> m_kinds;
    std::vector<std::string> m_waits[2];
    std::vector<std::string> m_altNames;
    int m_count = 0;
    int m_alts = 0;
    bool m_event = false;
};

} // namespace

GeneratedCase generateWorld(std::uint64_t seed) {
    return WorldGenerator(seed).generate(seed);
}

} // namespace yalta::gen
