#include "lang/printer.h"

#include "lang/text_writer.h"

#include <charconv>
#include <cmath>
#include <functional>
#include <vector>

namespace yalta::lang {

namespace {

std::string formatNumber(double value) {
    if (std::isinf(value))
        return value > 0 ? "inf" : "-inf";
    if (value == std::floor(value) && std::fabs(value) < 1e15)
        return std::to_string(static_cast<long long>(value));
    // The shortest text that reads back as the same double; positional unless that is
    // long (1e-12), so that 0.0005 stays 0.0005.
    char buffer[400];
    auto fixed = std::to_chars(buffer, buffer + sizeof buffer, value, std::chars_format::fixed);
    if (fixed.ec == std::errc() && fixed.ptr - buffer <= 20)
        return std::string(buffer, fixed.ptr);
    auto shortest = std::to_chars(buffer, buffer + sizeof buffer, value);
    return std::string(buffer, shortest.ptr);
}

std::string quote(const std::string &text) {
    std::string out = "\"";
    for (char c : text) {
        switch (c) {
        case '"':
            out += "\\\"";
            break;
        case '\\':
            out += "\\\\";
            break;
        case '\n':
            out += "\\n";
            break;
        case '\t':
            out += "\\t";
            break;
        default:
            out += c;
        }
    }
    return out + '"';
}

// Writes the AST through a TextWriter, one function per construct, in the order and
// shape of language.md §2-§4.
class Printer {
public:
    // placing: the printer fills the places of the term nodes it prints (their own, their
    // names', their guards'), whose program the caller holds as non-const.
    explicit Printer(TextWriter &writer, bool placing = false)
        : w(writer)
        , m_placing(placing) {}

    void program(const Program &p);
    void node(const Node &n);
    void expr(const Expr &e);

private:
    void effect(const Effect &e);
    void binding(const Binding &b);
    void rule(const Rule &r);
    void action(const ActionDecl &a);
    void sync(const SyncDecl &s);
    void classDecl(const ClassDecl &c);
    void plan(const PlanDecl &p);
    void guard(const Guard &g);
    void state(const Node &n);
    void sexpr(const SExpr &s);
    // Prints each item with f, telling the writer which one is the last.
    template<class Items, class F>
    void each(const Items &items, F &&f) {
        for (std::size_t i = 0; i < items.size(); ++i) {
            if (i + 1 == items.size())
                w.last();
            f(items[i]);
        }
    }

    // Where the writer puts the place of what it writes next, when placing.
    SourcePos *placeOf(const SourcePos &pos) const {
        return m_placing ? const_cast<SourcePos *>(&pos) : nullptr;
    }

    TextWriter &w;
    bool m_placing;
};

void Printer::expr(const Expr &e) {
    switch (e.kind) {
    case ExprKind::Number:
        w.atom(formatNumber(e.number));
        return;
    case ExprKind::String:
        w.atom(quote(e.text));
        return;
    case ExprKind::Boolean:
        w.atom(e.boolean ? "true" : "false");
        return;
    case ExprKind::Param:
        w.atom(e.text);
        return;
    case ExprKind::DataRef:
        w.atom("*" + e.text);
        return;
    case ExprKind::Call:
        w.list([&] {
            w.atom(e.text);
            each(e.args, [&](const Expr &arg) { expr(arg); });
        });
        return;
    }
}

void Printer::effect(const Effect &e) {
    w.list([&] {
        w.atom(effectKeyword(e.kind));
        switch (e.kind) {
        case EffectKind::Add:
        case EffectKind::Del:
            w.last();
            expr(e.expr);
            break;
        case EffectKind::Set:
            w.atom("*" + e.text);
            w.last();
            expr(e.expr);
            break;
        case EffectKind::Alarm:
            w.atom(quote(e.text));
            break;
        case EffectKind::Backup:
            w.atom(e.text);
            break;
        case EffectKind::Stop:
        case EffectKind::End:
        case EffectKind::Interrupt:
            break;
        }
    });
}

void Printer::binding(const Binding &b) {
    w.list([&] {
        w.atom(b.name.text);
        w.last();
        expr(b.value);
    });
}

void Printer::rule(const Rule &r) {
    w.atom("rule");
    w.atom(r.name.text);
    w.list([&] {
        w.atom("when");
        expr(r.when);
    });
    w.last();
    w.list([&] {
        w.atom("then");
        each(r.then, [&](const Effect &e) { effect(e); });
    });
}

void Printer::action(const ActionDecl &a) {
    w.atom("action");
    w.atom(a.name.text);
    w.atom(a.className.text);
    each(a.actuals, [&](const Binding &b) { binding(b); });
}

void Printer::sync(const SyncDecl &s) {
    w.atom("sync");
    w.atom(s.name.text);
    each(s.rules, [&](const SyncRule &r) {
        w.list([&] {
            w.atom(r.kind == SyncKind::Before ? "before" : "with");
            w.atom(r.first.text);
            w.atom(r.second.text);
        });
    });
}

void Printer::classDecl(const ClassDecl &c) {
    // The clauses present, in printing order, each as a function that prints it; a
    // class has a handful, so the indirection costs nothing and lets `each` mark the last.
    std::vector<std::function<void()>> clauses;
    auto clause = [&](ClassClause which, bool present, std::function<void()> items) {
        const Comments &lines = c.clauseComments[static_cast<int>(which)];
        if (!present && lines.empty())
            return;
        clauses.push_back([this, which, &lines, items = std::move(items)] {
            w.comments(lines);
            w.list([&] {
                w.atom(clauseKeyword(which));
                items();
            });
        });
    };
    clause(ClassClause::Kind, c.kind.has_value(), [&] { w.atom(classKindName(*c.kind)); });
    clause(ClassClause::Params, !c.params.empty(), [&] {
        for (const Name &p : c.params)
            w.atom(p.text);
    });
    clause(ClassClause::Duration, c.duration.has_value(), [&] {
        w.atom(formatNumber(c.duration->min));
        w.atom(formatNumber(c.duration->max));
    });
    clause(ClassClause::Mode, c.mode.has_value(), [&] { w.atom(modeName(*c.mode)); });
    clause(ClassClause::Primitive, c.primitive.has_value(), [&] {
        w.atom(c.primitive->name.text);
        each(c.primitive->args, [&](const Binding &b) { binding(b); });
    });
    clause(ClassClause::Pre, !c.pre.empty(), [&] { each(c.pre, [&](const Expr &e) { expr(e); }); });
    for (const Rule &r : c.rules)
        clauses.push_back([&] {
            w.comments(r.comments);
            w.list([&] { rule(r); });
        });
    clause(ClassClause::Effects, !c.effects.empty(),
           [&] { each(c.effects, [&](const Effect &e) { effect(e); }); });
    for (const ActionDecl &a : c.actions)
        clauses.push_back([&] {
            w.comments(a.comments);
            w.list([&] { action(a); });
        });
    for (const SyncDecl &s : c.syncs)
        clauses.push_back([&] {
            w.comments(s.comments);
            w.list([&] { sync(s); });
        });
    clause(ClassClause::Body, c.body.has_value(), [&] {
        w.last();
        node(*c.body);
    });
    w.atom("class");
    w.atom(c.name.text);
    each(clauses, [](const std::function<void()> &print) { print(); });
}

void Printer::plan(const PlanDecl &p) {
    w.atom("plan");
    w.atom(p.name.text);
    w.list([&] {
        w.atom("params");
        each(p.params, [&](const Binding &b) { binding(b); });
    });
    w.last();
    node(p.body);
}

void Printer::guard(const Guard &g) {
    w.comments(g.comments);
    w.list(
        [&] {
            w.atom("condition");
            w.atom(g.condition.text, placeOf(g.condition.pos));
            if (g.state != State::Nil)
                w.atom(stateName(g.state));
        },
        TextWriter::kNoComments, placeOf(g.pos));
}

void Printer::state(const Node &n) {
    if (n.state != initialState(n.kind))
        w.atom(stateName(n.state));
}

void Printer::node(const Node &n) {
    w.comments(n.comments.leading());
    if (n.kind == NodeKind::Nothing) {
        w.atom("nothing", placeOf(n.pos));
        return;
    }
    w.list(
        [&] {
            w.atom(nodeKeyword(n.kind));
            switch (n.kind) {
            case NodeKind::Seq:
                each(n.children, [&](const Node &child) { node(child); });
                break;
            case NodeKind::Par:
            case NodeKind::Alt:
                state(n);
                w.atom(n.name.text, placeOf(n.name.pos));
                each(n.children, [&](const Node &branch) { node(branch); });
                break;
            case NodeKind::Cond:
            case NodeKind::Tq:
                for (std::size_t i = 0; i < n.children.size(); ++i) {
                    if (i < n.guards.size())
                        guard(n.guards[i]);
                    if (i + 1 == n.children.size())
                        w.last();
                    node(n.children[i]);
                }
                break;
            case NodeKind::Act:
                w.atom(actTypeName(n.actType));
                w.atom(n.name.text, placeOf(n.name.pos));
                state(n);
                break;
            case NodeKind::React:
                w.atom(n.name.text, placeOf(n.name.pos));
                state(n);
                break;
            case NodeKind::Nothing:
                break;
            }
        },
        n.comments.trailing(), placeOf(n.pos));
}

void Printer::sexpr(const SExpr &s) {
    switch (s.kind) {
    case SExpr::Kind::Symbol:
        w.atom(s.text);
        return;
    case SExpr::Kind::DataRef:
        w.atom("*" + s.text);
        return;
    case SExpr::Kind::String:
        w.atom(quote(s.text));
        return;
    case SExpr::Kind::Number:
        w.atom(formatNumber(s.number));
        return;
    case SExpr::Kind::List:
        w.list([&] { each(s.items, [&](const SExpr &item) { sexpr(item); }); });
        return;
    }
}

void Printer::program(const Program &p) {
    if (p.header)
        w.form(p.header->comments, [&] {
            w.atom("yalta");
            w.atom(std::to_string(p.header->version));
        });
    for (const RelationDecl &r : p.relations)
        w.form(r.comments, [&] {
            w.atom("relation");
            w.atom(r.name.text);
            w.atom(std::to_string(r.arity));
        });
    for (const EventDecl &e : p.events)
        w.form(e.comments, [&] {
            w.atom("event");
            w.atom(e.name.text);
            if (!e.description.empty())
                w.atom(quote(e.description));
        });
    for (const ConditionDecl &c : p.conditions)
        w.form(c.comments, [&] {
            w.atom("condition");
            w.atom(c.name.text);
            expr(c.expr);
        });
    for (const ClassDecl &c : p.classes)
        w.form(
            c.comments, [&] { classDecl(c); }, c.trailing);
    for (const ActionDecl &a : p.actions)
        w.form(a.comments, [&] { action(a); });
    for (const SyncDecl &s : p.syncs)
        w.form(s.comments, [&] { sync(s); });
    for (const Rule &r : p.rules)
        w.form(r.comments, [&] { rule(r); });
    if (p.plan)
        w.form(
            p.plan->comments, [&] { plan(*p.plan); }, p.plan->trailing);
    if (p.checkpoint)
        w.form(p.checkpoint->comments, [&] {
            w.atom("checkpoint");
            each(p.checkpoint->items, [&](const SExpr &item) { sexpr(item); });
        });
    w.closingComments(p.trailing);
}

} // namespace

std::string print(const Program &program) {
    TextWriter writer;
    Printer(writer).program(program);
    return writer.finish();
}

std::string printPlacingTerms(Program &program) {
    TextWriter writer;
    Printer(writer, true).program(program);
    return writer.finish();
}

std::string printNode(const Node &node) {
    TextWriter writer;
    writer.root([&] { Printer(writer).node(node); });
    std::string text = writer.finish();
    // Comments above the node open with a line break, and finish() ends the last line.
    std::size_t first = text.find_first_not_of('\n');
    std::size_t last = text.find_last_not_of('\n');
    return first == std::string::npos ? std::string() : text.substr(first, last - first + 1);
}

std::string printExpr(const Expr &expr) {
    TextWriter writer;
    writer.root([&] { Printer(writer).expr(expr); });
    std::string text = writer.finish();
    std::size_t first = text.find_first_not_of('\n');
    std::size_t last = text.find_last_not_of('\n');
    return first == std::string::npos ? std::string() : text.substr(first, last - first + 1);
}

} // namespace yalta::lang
