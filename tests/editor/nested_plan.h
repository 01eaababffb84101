#pragma once

#include <string>
#include <vector>

namespace yalta::editor::test {

// Pars of five branches one under the other, each branch an action, a cond of two
// branches and a nested par; every par has its own sync graph joining its branches'
// first actions: the shape the studio's benchmark edits (tests/bench/plan_generator.cpp),
// with links. 20 actions per par, none used twice, no error.
inline std::string nestedPlan(int pars) {
    std::string text = "(class step (kind atomic))\n(condition ok (= 1 1))\n";
    std::string term;
    int next = 0;
    auto act = [&](std::string *name = nullptr) {
        const std::string instance = "a" + std::to_string(next++);
        text += "(action " + instance + " step)\n";
        if (name)
            *name = instance;
        return "(act ActAtom " + instance + ")";
    };
    for (int p = 0; p < pars; ++p) {
        term += "\n (par S" + std::to_string(p);
        std::vector<std::string> firsts(5);
        for (int b = 0; b < 5; ++b) {
            const std::string first = act(&firsts[static_cast<std::size_t>(b)]);
            const std::string second = act(), third = act(), fourth = act();
            term += "\n  (seq " + first + " (cond (condition ok) (seq " + second
                    + ") (condition T) (seq nothing)) (par none (seq " + third + ") (seq "
                    + fourth + ")))";
        }
        term += ")";
        text += "(sync S" + std::to_string(p) + " (before " + firsts[0] + " " + firsts[1]
                + ") (with " + firsts[2] + " " + firsts[3] + ") (before " + firsts[0] + " "
                + firsts[4] + "))\n";
    }
    return text + "(plan nested (params) (seq" + term + "))\n";
}

} // namespace yalta::editor::test
