#pragma once

#include <string>
#include <vector>

namespace yalta::gen {

// A plan term as the generators build it, before it is written out: one struct for every
// construct, as lang::Node has, but with only what the text needs.
struct Term {
    enum class Kind { Seq, Par, Cond, Tq, Alt, React, Act, Nothing };
    Kind kind = Kind::Nothing;
    std::string name;                // Par: sync or none; Alt: number; React: event; Act: instance
    std::string actType;             // Act: ActAtom, ActCont, ActComp
    std::vector<std::string> guards; // Cond: one per branch; Tq: the loop's condition
    std::vector<Term> children;

    static Term seq(std::vector<Term> instructions) {
        Term t;
        t.kind = Kind::Seq;
        t.children = std::move(instructions);
        return t;
    }
};

// The term as plan text, on one line.
std::string termText(const Term &term);

// A par branch's synchronisation vertices in term order: its actions, not those inside a
// nested par; `direct` when the action is an instruction of the branch itself (it always
// runs), not inside a cond, alt or tq.
struct Vertex {
    std::string instance;
    bool direct = false;
};
std::vector<Vertex> verticesOf(const Term &branch);

} // namespace yalta::gen
