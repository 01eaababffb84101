// The script of a scripted case (cli.md §2): for each action, condition, alternative,
// event and data path the plan can ask about, an answer (or none), and some noise.

#include "generated_script.h"

namespace yalta::gen {

namespace {

class ScriptWriter {
public:
    ScriptWriter(const ScriptFacts &facts, Random &rng)
        : m_facts(facts)
        , m_rng(rng) {}

    std::string delay() { return std::to_string(m_rng.range(0, 3)); }

    void actionLines(const std::string &a, char kind, std::vector<std::string> &lines) {
        int pre = m_rng.range(0, 99);
        if (pre < 12) {
            lines.push_back("on Qact(" + a + ", pre) send Ract(" + a
                            + ", nok, \"not ready\") times 1");
            static const std::vector<std::string> answers = {"redo", "terminate", "back"};
            std::string answer = m_rng.pick(answers);
            if (answer == "back") // refused after a precondition failure, then terminate
                lines.push_back("on Qalarm(" + a + ", pre) after " + delay() + " send Ract(" + a
                                + ", back), Ract(" + a + ", terminate) times 2");
            else if (m_rng.chance(90))
                lines.push_back("on Qalarm(" + a + ", pre) after " + delay() + " send Ract(" + a
                                + ", " + answer + ") times 2");
        } else if (pre < 15) {
            // The question goes to a rule that sends something nobody uses.
            lines.push_back("on Qact(" + a + ", pre) send Revent(unused)");
        }
        if (kind != 'a')
            return;
        int start = m_rng.range(0, 99);
        if (start < 15) {
            lines.push_back("on Qact(" + a + ", start) after " + delay() + " send Ract(" + a
                            + ", stop, \"obstacle\") times 1");
            static const std::vector<std::string> answers = {"back", "redo", "terminate"};
            lines.push_back("on Qalarm(" + a + ", interrupt) after " + delay() + " send Ract(" + a
                            + ", " + m_rng.pick(answers) + ") times 2");
        } else if (start < 25) {
            lines.push_back("on Qact(" + a + ", start) after " + delay() + " send Ract(" + a
                            + ", end)");
        } else if (start < 28) {
            // Two answers in one reaction: stop wins over end (semantics.md §3).
            lines.push_back("on Qact(" + a + ", start) after 1 send Ract(" + a + ", end), Ract(" + a
                            + ", stop) times 1");
            lines.push_back("on Qalarm(" + a + ", interrupt) send Ract(" + a + ", back) times 2");
        }
    }

    std::string scriptText() {
        std::vector<std::string> lines;
        for (const std::string &a : m_facts.order)
            actionLines(a, m_facts.kinds.at(a), lines);
        for (const auto &[alt, branches] : m_facts.alts) {
            int r = m_rng.range(0, 99);
            if (r < 10)
                continue; // unanswered
            std::string i = std::to_string(m_rng.range(1, branches));
            if (r < 20) // out of range first: ignored with the reason
                lines.push_back("on Qalt(" + alt + ") send Ralt(" + alt + ", "
                                + std::to_string(branches + 1) + "), Ralt(" + alt + ", " + i + ")");
            else
                lines.push_back("on Qalt(" + alt + ") after " + delay() + " send Ralt(" + alt + ", "
                                + i + ")");
        }
        for (const std::string &c : m_facts.conditions) {
            if (m_rng.chance(5))
                continue;
            lines.push_back("on Qcond(" + c + ") send Rcond(" + c + ", ok) times "
                            + std::to_string(m_rng.range(1, 2)));
            lines.push_back("on Qcond(" + c + ") after " + delay() + " send Rcond(" + c + ", "
                            + (m_rng.chance(70) ? "nok" : "ok") + ") times 3");
            lines.push_back("on Qcond(" + c + ") send Rcond(" + c + ", nok)");
        }
        for (const std::string &e : m_facts.events) {
            int r = m_rng.range(0, 99);
            if (r < 50)
                lines.push_back("on Qevent(" + e + ") after " + delay() + " send Revent(" + e
                                + ")");
            else if (r < 85)
                lines.push_back("at " + std::to_string(m_rng.range(0, 8)) + " send Revent(" + e
                                + ")");
        }
        for (int v = 0; v < 4; ++v)
            if (m_rng.chance(95))
                lines.push_back("on Qval(v" + std::to_string(v) + ") send Rval($1, "
                                + std::to_string(m_rng.range(0, 4)) + ")");
        noise(lines);
        lines.push_back("on Qact(*, pre) send Ract($1, ok)");
        lines.push_back("on Qact(*, start) after 1 send Ract($1, end)");
        lines.push_back("on Qact(*, back) after 1 send Ract($1, end)");
        if (m_rng.chance(70))
            lines.push_back("on Qalarm(*, pre) after 1 send Ract($1, terminate) times 4");
        std::string text;
        for (const std::string &l : lines)
            text += l + "\n";
        return text;
    }

    // Operator inputs at fixed times: stops of running (or not running) actions, answers
    // nobody asked for, an event nobody waits for, an input with too many arguments.
    void noise(std::vector<std::string> &lines) {
        int count = m_rng.range(0, 3);
        for (int i = 0; i < count; ++i) {
            std::string at = "at " + std::to_string(m_rng.range(0, 10)) + " send ";
            std::string a = m_facts.order.empty() ? "ghost" : m_rng.pick(m_facts.order);
            switch (m_rng.range(0, 6)) {
            case 0:
                lines.push_back(at + "Ract(" + a + ", stop)");
                break;
            case 1:
                lines.push_back(at + "Ract(" + a + ", redo)");
                break;
            case 2:
                lines.push_back(at + "Revent(unused)");
                break;
            case 3:
                lines.push_back(at + "Rcond(c0, ok)");
                break;
            case 4:
                lines.push_back(at + "Ract(" + a + ", end, \"why\")");
                break;
            case 5:
                lines.push_back(at + "Ralt(99, 1)");
                break;
            default:
                lines.push_back(at + "Ract(" + a + ", terminate)");
                break;
            }
        }
    }

private:
    const ScriptFacts &m_facts;
    Random &m_rng;
};

} // namespace

std::string scriptFor(const ScriptFacts &facts, Random &rng) {
    return ScriptWriter(facts, rng).scriptText();
}

} // namespace yalta::gen
