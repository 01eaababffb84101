#include "lang/checker.h"

#include "lang/check_context.h"

#include <unordered_map>

namespace yalta::lang {

namespace detail {

std::string lineRef(SourcePos pos)
{
    return "line " + std::to_string(pos.line);
}

bool Scope::hasParam(const std::string &name) const
{
    if (anyParam)
        return true;
    if (owner)
        return owner->hasParam(name);
    if (plan)
        for (const Binding &b : plan->params)
            if (b.name.text == name)
                return true;
    return false;
}

std::string Scope::describe() const
{
    if (owner)
        return "class '" + owner->name.text + "'";
    return plan ? "plan '" + plan->name.text + "'" : "the plan";
}

const ClassDecl *CheckContext::classOf(const ActionDecl &action) const
{
    auto it = classes.find(action.className.text);
    return it == classes.end() ? nullptr : it->second;
}

} // namespace detail

namespace {

using namespace detail;

// Fills a name table; a second declaration of a name in one namespace is an error.
template<class Decl>
void declare(CheckContext &ctx, std::unordered_map<std::string_view, const Decl *> &table,
             const std::vector<Decl> &decls, const char *what)
{
    table.reserve(decls.size());
    for (const Decl &decl : decls) {
        auto [it, fresh] = table.emplace(decl.name.text, &decl);
        if (!fresh) {
            ctx.error(decl.name.pos, std::string("duplicate ") + what + " '" + decl.name.text
                                         + "' (first declared at " + lineRef(it->second->name.pos)
                                         + ")");
            ctx.used.insert(&decl); // reported once, as a duplicate, not again as unused
        }
    }
}

void checkUniqueNames(CheckContext &ctx, const std::vector<Name> &names, const std::string &what)
{
    std::unordered_map<std::string_view, SourcePos> seen;
    for (const Name &n : names) {
        auto [it, fresh] = seen.emplace(n.text, n.pos);
        if (!fresh)
            ctx.error(n.pos, "duplicate " + what + " '" + n.text + "' (first at "
                                 + lineRef(it->second) + ")");
    }
}

void checkActionDecl(CheckContext &ctx, const ActionDecl &action, const Scope &scope)
{
    std::vector<Name> given;
    for (const Binding &b : action.actuals)
        given.push_back(b.name);
    checkUniqueNames(ctx, given, "parameter");
    for (const Binding &b : action.actuals)
        checkExpr(ctx, b.value, scope);
    if (action.className.text.empty())
        return; // its class could not be read: reported by the parser
    auto it = ctx.classes.find(action.className.text);
    if (it == ctx.classes.end()) {
        ctx.error(action.className.pos, "unknown class '" + action.className.text + "'");
        return;
    }
    const ClassDecl &cls = *it->second;
    ctx.used.insert(&cls);
    for (const Binding &b : action.actuals)
        if (!cls.hasParam(b.name.text))
            ctx.error(b.name.pos, "class '" + cls.name.text + "' has no parameter '" + b.name.text
                                      + "'");
    for (const Name &param : cls.params) {
        bool supplied = false;
        for (const Binding &b : action.actuals)
            supplied = supplied || b.name.text == param.text;
        // A `mode` parameter may fall back on the class's (mode ...) clause.
        if (!supplied && !(param.text == "mode" && cls.mode))
            ctx.error(action.name.pos, "action '" + action.name.text + "' lacks parameter '"
                                           + param.text + "' of class '" + cls.name.text + "'");
    }
}

void checkRules(CheckContext &ctx, const std::vector<Rule> &rules, const Scope &scope,
                EffectPlace place)
{
    std::vector<Name> names;
    for (const Rule &r : rules) {
        names.push_back(r.name);
        checkExpr(ctx, r.when, scope);
        checkEffects(ctx, r.then, scope, place);
    }
    checkUniqueNames(ctx, names, "rule");
}

void checkClass(CheckContext &ctx, const ClassDecl &cls)
{
    Scope scope{&cls, nullptr, nullptr};
    checkUniqueNames(ctx, cls.params, "parameter");
    bool composite = cls.kind == ClassKind::Composite;
    if (cls.body && !composite && cls.kind)
        ctx.error(cls.clause(ClassClause::Body), "body on class '" + cls.name.text + "' of kind "
                                                     + classKindName(*cls.kind)
                                                     + " (only a composite class has one)");
    if (composite && !cls.body)
        ctx.error(cls.name.pos, "composite class '" + cls.name.text + "' has no body");
    if (composite && cls.primitive)
        ctx.error(cls.clause(ClassClause::Primitive),
                  "primitive on composite class '" + cls.name.text
                      + "' (a composite runs its body; atomic and continuous classes map to "
                        "primitives)");
    if (!composite && cls.kind) {
        for (const ActionDecl &a : cls.actions)
            ctx.error(a.pos, "local action '" + a.name.text + "' in class '" + cls.name.text
                                 + "', which is not composite");
        for (const SyncDecl &s : cls.syncs)
            ctx.error(s.pos, "sync '" + s.name.text + "' in class '" + cls.name.text
                                 + "', which is not composite");
    }
    if (cls.primitive)
        for (const Binding &arg : cls.primitive->args)
            checkExpr(ctx, arg.value, scope);
    for (const Expr &pre : cls.pre)
        checkExpr(ctx, pre, scope);
    checkRules(ctx, cls.rules, scope, EffectPlace::ClassRule);
    checkEffects(ctx, cls.effects, scope, EffectPlace::ClassEffects);

    auto &locals = ctx.localActions[&cls];
    declare(ctx, locals, cls.actions, "action");
    std::unordered_map<std::string_view, const SyncDecl *> syncs;
    declare(ctx, syncs, cls.syncs, "sync");
    for (const ActionDecl &a : cls.actions)
        checkActionDecl(ctx, a, scope);
}

// A composite class whose body uses itself, directly or through others.
void checkRecursion(CheckContext &ctx)
{
    enum class Mark { White, Grey, Black };
    std::unordered_map<const ClassDecl *, Mark> mark;
    std::vector<const ClassDecl *> path;
    auto usedClasses = [&](const ClassDecl &cls) {
        std::vector<const ClassDecl *> out;
        if (!cls.body)
            return out;
        const auto &locals = ctx.localActions[&cls];
        std::vector<const Node *> todo{&*cls.body};
        while (!todo.empty()) {
            const Node *n = todo.back();
            todo.pop_back();
            if (n->kind == NodeKind::Act) {
                auto it = locals.find(n->name.text);
                if (it != locals.end())
                    if (const ClassDecl *used = ctx.classOf(*it->second))
                        out.push_back(used);
            }
            for (const Node &child : n->children)
                todo.push_back(&child);
        }
        return out;
    };
    // Depth-first over classes; the class graph is small, recursion on it is bounded by
    // the number of classes.
    auto visit = [&](auto &&self, const ClassDecl *cls) -> void {
        mark[cls] = Mark::Grey;
        path.push_back(cls);
        for (const ClassDecl *next : usedClasses(*cls)) {
            Mark m = mark.count(next) ? mark[next] : Mark::White;
            if (m == Mark::Grey) {
                std::string cycle;
                bool on = false;
                for (const ClassDecl *c : path) {
                    on = on || c == next;
                    if (on)
                        cycle += c->name.text + " -> ";
                }
                cycle += next->name.text;
                ctx.error(next->name.pos, "composite class '" + next->name.text
                                              + "' uses itself: " + cycle);
            } else if (m == Mark::White) {
                self(self, next);
            }
        }
        path.pop_back();
        mark[cls] = Mark::Black;
    };
    for (const ClassDecl &cls : ctx.program.classes)
        if (!mark.count(&cls))
            visit(visit, &cls);
}

void warnUnused(CheckContext &ctx)
{
    const Program &p = ctx.program;
    for (const ClassDecl &c : p.classes) {
        if (!ctx.used.count(&c))
            ctx.warning(c.name.pos, "unused class '" + c.name.text + "'");
        for (const ActionDecl &a : c.actions)
            if (!ctx.used.count(&a))
                ctx.warning(a.name.pos, "unused action '" + a.name.text + "' (class '"
                                            + c.name.text + "' never runs it)");
        for (const SyncDecl &s : c.syncs)
            if (!ctx.used.count(&s))
                ctx.warning(s.name.pos, "unused sync '" + s.name.text + "'");
    }
    for (const ActionDecl &a : p.actions)
        if (!ctx.used.count(&a) && p.plan) // without a plan, "no plan" says it all
            ctx.warning(a.name.pos, "unused action '" + a.name.text + "'");
    for (const ConditionDecl &c : p.conditions)
        if (!ctx.used.count(&c))
            ctx.warning(c.name.pos, "unused condition '" + c.name.text + "'");
    for (const EventDecl &e : p.events)
        if (!ctx.used.count(&e))
            ctx.warning(e.name.pos, "unused event '" + e.name.text + "'");
    for (const SyncDecl &s : p.syncs)
        if (!ctx.used.count(&s))
            ctx.warning(s.name.pos, "unused sync '" + s.name.text + "'");
}

} // namespace

Diagnostics check(const Program &program, CheckOptions options)
{
    CheckContext ctx(program);
    declare(ctx, ctx.relations, program.relations, "relation");
    declare(ctx, ctx.events, program.events, "event");
    declare(ctx, ctx.conditions, program.conditions, "condition");
    declare(ctx, ctx.classes, program.classes, "class");
    declare(ctx, ctx.actions, program.actions, "action");
    declare(ctx, ctx.syncs, program.syncs, "sync");

    // A condition may name parameters; which exist is checked where it is used.
    Scope conditionScope{nullptr, nullptr, nullptr, true};
    for (const ConditionDecl &c : program.conditions)
        checkExpr(ctx, c.expr, conditionScope);
    for (const ClassDecl &cls : program.classes)
        checkClass(ctx, cls);
    checkRecursion(ctx);

    const PlanDecl *plan = program.plan ? &*program.plan : nullptr;
    Scope planScope{nullptr, plan, &ctx.actions};
    for (const ActionDecl &a : program.actions)
        checkActionDecl(ctx, a, planScope);
    checkRules(ctx, program.rules, planScope, EffectPlace::PlanRule);

    for (const ClassDecl &cls : program.classes) {
        if (!cls.body || cls.kind != ClassKind::Composite)
            continue;
        Scope body{&cls, nullptr, &ctx.localActions[&cls]};
        checkTerm(ctx, *cls.body, body);
    }
    if (plan) {
        std::vector<Name> params;
        Scope constants{nullptr, nullptr, &ctx.actions};
        for (const Binding &b : plan->params) {
            params.push_back(b.name);
            checkExpr(ctx, b.value, constants);
        }
        checkUniqueNames(ctx, params, "parameter");
        checkTerm(ctx, plan->body, planScope);
    } else {
        bool empty = program.classes.empty() && program.actions.empty() && program.relations.empty()
                     && program.events.empty() && program.conditions.empty()
                     && program.syncs.empty() && program.rules.empty() && !program.header;
        ctx.error({1, 1}, empty ? "empty file: no plan (a file holds one (plan NAME ...))"
                                : "no plan (a file holds one (plan NAME (params ...) (seq ...)))");
    }
    if (options.warnUnused)
        warnUnused(ctx);
    sortByPlace(ctx.diagnostics);
    return std::move(ctx.diagnostics);
}

} // namespace yalta::lang
