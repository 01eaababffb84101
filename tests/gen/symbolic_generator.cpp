// Symbolic plans for the embedded world: no primitive and no duration, so that `run`
// against the embedded world and `simulate` take the same path and must start the same
// actions in the same order.

#include "gen_random.h"
#include "generated_case.h"
#include "term.h"

namespace yalta::gen {

namespace {

// Symbolic plans: facts only. Actions have no primitive and no duration; conditions read
// facts that effects change; alternatives and events come from the script.
class SymbolicGenerator {
public:
    explicit SymbolicGenerator(std::uint64_t seed)
        : m_rng(seed) {}

    GeneratedCase generate(std::uint64_t seed) {
        GeneratedCase c;
        c.seed = seed;
        c.kind = CaseKind::Symbolic;
        Term root = seq(0);
        c.plan =
            "(yalta 1)\n(relation done 1)\n(event go \"go\")\n"
            "(condition fait0 (done \"f0\"))\n(condition fait1 (done \"f1\"))\n"
            "(condition pas0 (not (done \"f0\")))\n"
            "(class marque (kind atomic) (params f) (effects (add (done f))))\n"
            "(class efface (kind atomic) (params f) (effects (del (done f))))\n"
            "(class pas (kind atomic) (pre (free \"bras1\")))\n"
            "(class groupe (kind composite) (params f)\n"
            "  (action g1 marque (f f)) (action g2 pas)\n"
            "  (body (seq (act ActAtom g1) (par none (seq (act ActAtom g2)) (seq nothing)))))\n"
            "(relation free 1)\n";
        for (const std::string &d : m_decls)
            c.plan += d + "\n";
        c.plan += "(plan symbolique (params) " + termText(root) + ")\n";
        for (int a = 1; a <= m_alts; ++a)
            c.script += "on Qalt(" + std::to_string(a) + ") send Ralt(" + std::to_string(a) + ", "
                        + std::to_string(m_rng.range(1, 2)) + ")\n";
        if (m_event)
            c.script += "at 1 send Revent(go)\n";
        c.kinds = m_kinds;
        return c;
    }

private:
    Term action() {
        static const std::vector<std::string> classes = {"marque", "efface", "pas", "groupe"};
        const std::string &cls = m_rng.pick(classes);
        std::string name = "s" + std::to_string(m_count++);
        if (cls == "groupe") {
            m_decls.push_back("(action " + name + " groupe (f \"f1\"))");
            m_kinds[name] = 'm';
            m_kinds[name + ".g1"] = 'a';
            m_kinds[name + ".g2"] = 'a';
            Term t;
            t.kind = Term::Kind::Act;
            t.name = name;
            t.actType = "ActComp";
            return t;
        }
        m_decls.push_back(
            "(action " + name + " " + cls
            + (cls == "pas" ? "" : " (f \"f" + std::to_string(m_rng.range(0, 1)) + "\")") + ")");
        m_kinds[name] = 'a';
        Term t;
        t.kind = Term::Kind::Act;
        t.name = name;
        t.actType = "ActAtom";
        return t;
    }

    Term seq(int depth) {
        std::vector<Term> out;
        int n = depth == 0 ? m_rng.range(2, 4) : m_rng.range(1, 3);
        for (int i = 0; i < n; ++i) {
            int r = depth >= 2 ? 0 : m_rng.range(0, 9);
            Term t;
            if (r < 5) {
                out.push_back(action());
                continue;
            }
            if (r < 7) {
                t.kind = Term::Kind::Par;
                t.name = "none";
                t.children = {seq(depth + 1), seq(depth + 1)};
            } else if (r < 8) {
                t.kind = Term::Kind::Cond;
                t.guards = {m_rng.chance(50) ? "fait0" : "fait1", "T"};
                t.children = {seq(depth + 1), seq(depth + 1)};
            } else if (r < 9) {
                t.kind = Term::Kind::Alt;
                t.name = std::to_string(++m_alts);
                t.children = {seq(depth + 1), seq(depth + 1)};
            } else {
                t.kind = Term::Kind::Tq; // runs while f0 is not done: its body marks it
                t.guards = {"pas0"};
                Term mark;
                mark.kind = Term::Kind::Act;
                mark.name = "s" + std::to_string(m_count++);
                mark.actType = "ActAtom";
                m_kinds[mark.name] = 'a';
                m_decls.push_back("(action " + mark.name + " marque (f \"f0\"))");
                t.children = {Term::seq({mark})};
            }
            out.push_back(t);
        }
        if (depth == 0 && m_rng.chance(30)) {
            Term r;
            r.kind = Term::Kind::React;
            r.name = "go";
            m_event = true;
            out.push_back(r);
        }
        return Term::seq(std::move(out));
    }

    Random m_rng;
    std::vector<std::string> m_decls;
    std::map<std::string, char> m_kinds;
    int m_count = 0;
    int m_alts = 0;
    bool m_event = false;
};

} // namespace

GeneratedCase generateSymbolic(std::uint64_t seed) {
    return SymbolicGenerator(seed).generate(seed);
}

} // namespace yalta::gen
