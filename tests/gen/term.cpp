#include "term.h"

namespace yalta::gen {

namespace {

void write(const Term &t, std::string &out) {
    using K = Term::Kind;
    switch (t.kind) {
    case K::Nothing:
        out += "nothing";
        return;
    case K::Act:
        out += "(act " + t.actType + " " + t.name + ")";
        return;
    case K::React:
        out += "(react " + t.name + ")";
        return;
    case K::Seq:
        out += "(seq";
        for (const Term &c : t.children) {
            out += ' ';
            write(c, out);
        }
        out += ')';
        return;
    case K::Par:
    case K::Alt:
        out += (t.kind == K::Par ? "(par " : "(alt ") + t.name;
        for (const Term &c : t.children) {
            out += ' ';
            write(c, out);
        }
        out += ')';
        return;
    case K::Cond:
    case K::Tq:
        out += t.kind == K::Cond ? "(cond" : "(tq";
        for (std::size_t i = 0; i < t.children.size(); ++i) {
            out += " (condition " + t.guards[i] + ") ";
            write(t.children[i], out);
        }
        out += ')';
        return;
    }
}

void collect(const Term &t, bool direct, std::vector<Vertex> &out) {
    using K = Term::Kind;
    if (t.kind == K::Act) {
        out.push_back({t.name, direct});
        return;
    }
    if (t.kind == K::Par)
        return; // a nested par has its own graph
    bool inner = direct && t.kind == K::Seq;
    for (const Term &c : t.children)
        collect(c, inner, out);
}

} // namespace

std::string termText(const Term &term) {
    std::string out;
    write(term, out);
    return out;
}

std::vector<Vertex> verticesOf(const Term &branch) {
    std::vector<Vertex> out;
    collect(branch, true, out);
    return out;
}

} // namespace yalta::gen
