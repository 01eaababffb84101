#include "plan_generator.h"

namespace yalta::bench {

std::string generatePlan(int actions) {
    int pars = actions / 10;
    std::string text = "(yalta 1)\n\n(class step (kind atomic) (params who) (duration 1 3))\n\n";
    text.reserve(static_cast<std::size_t>(actions) * 60);
    for (int a = 0; a < pars * 10; ++a)
        text += "(action a" + std::to_string(a) + " step (who \"bras" + std::to_string(a % 2 + 1)
                + "\"))\n";
    for (int p = 0; p < pars; ++p) {
        std::string b = "a" + std::to_string(p * 10);
        text += "(sync G" + std::to_string(p) + " (before a" + std::to_string(p * 10) + " a"
                + std::to_string(p * 10 + 6) + ") (with a" + std::to_string(p * 10 + 2) + " a"
                + std::to_string(p * 10 + 7) + "))\n";
    }
    text += "\n(plan generated (params)\n  (seq\n";
    for (int p = 0; p < pars; ++p) {
        text += "    (par G" + std::to_string(p);
        for (int branch = 0; branch < 2; ++branch) {
            text += "\n      (seq";
            for (int k = 0; k < 5; ++k)
                text += " (act ActAtom a" + std::to_string(p * 10 + branch * 5 + k) + ")";
            text += ")";
        }
        text += ")\n";
    }
    text += "))\n";
    return text;
}

std::string generateChainedPar(int branches) {
    std::string text = "(class step (kind atomic))\n";
    std::string sync = "(sync chain";
    std::string par = "(plan chained (params) (seq (par chain";
    for (int i = 0; i < branches; ++i) {
        text += "(action a" + std::to_string(i) + " step)\n";
        par += " (seq (act ActAtom a" + std::to_string(i) + "))";
        if (i > 0)
            sync += " (before a" + std::to_string(i - 1) + " a" + std::to_string(i) + ")";
    }
    return text + sync + ")\n" + par + ")))\n";
}

std::string generateNestedPlan(int actions) {
    const int branches = actions / 10;
    std::string text = "(class step (kind atomic) (duration 1 3))\n"
                       "(condition ready (= 1 1))\n";
    for (int a = 0; a < branches * 10; ++a)
        text += "(action a" + std::to_string(a) + " step)\n";
    int next = 0;
    auto act = [&next] {
        return "(act ActAtom a" + std::to_string(next++) + ")";
    };
    text += "(plan nested (params)\n  (seq\n";
    for (int b = 0; b < branches; ++b) {
        if (b % 5 == 0)
            text += "    (par none\n";
        text += "      (seq " + act() + " " + act() + " (cond (condition ready) (seq " + act() + " "
                + act() + ") (condition T) (seq " + act() + "))\n";
        text += "        (par none (seq " + act() + " " + act() + ") (seq " + act() + ")) " + act()
                + " " + act() + ")\n";
        if (b % 5 == 4)
            text += "    )\n";
    }
    text += "))\n";
    return text;
}

} // namespace yalta::bench
