#include "lang/checker.h"

#include "lang/check_context.h"

#include <set>
#include <unordered_map>

namespace yalta::lang {

namespace detail {

std::string lineRef(SourcePos pos) {
    return "line " + std::to_string(pos.line);
}

bool Scope::hasParam(const std::string &name) const {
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

std::string Scope::describe() const {
    if (owner)
        return "class '" + owner->name.text + "'";
    return plan ? "plan '" + plan->name.text + "'" : "the plan";
}

const ClassDecl *CheckContext::classOf(const ActionDecl &action) {
    auto it = classes.find(action.className.text);
    if (it == classes.end())
        return nullptr;
    it->second.used = true;
    return it->second.decl;
}

} // namespace detail

namespace {

using namespace detail;

// Fills a name table; a second declaration of a name in one namespace is an error.
// Fills a name table; a second declaration of a name in one namespace is an error (and
// only the first is in the table: the second is not reported again as unused).
template<class Decl>
void declare(CheckContext &ctx,
             Table<Decl> &table,
             const std::vector<Decl> &decls,
             const char *what) {
    table.reserve(decls.size());
    for (const Decl &decl : decls) {
        auto [it, fresh] = table.try_emplace(decl.name.text, Entry<Decl>{&decl, false, {}});
        if (!fresh)
            ctx.error(decl.name.pos, std::string("duplicate ") + what + " '" + decl.name.text
                                         + "' (first declared at "
                                         + lineRef(it->second.decl->name.pos) + ")");
    }
}

// Names of one short list (parameters, bindings, rules) are unique; the lists are short,
// so comparing pairs costs less than a table.
template<class Item, class GetName>
void checkUniqueNames(CheckContext &ctx,
                      const std::vector<Item> &items,
                      GetName name,
                      const std::string &what) {
    for (std::size_t i = 1; i < items.size(); ++i) {
        for (std::size_t j = 0; j < i; ++j) {
            if (name(items[i]).text == name(items[j]).text) {
                ctx.error(name(items[i]).pos, "duplicate " + what + " '" + name(items[i]).text
                                                  + "' (first at " + lineRef(name(items[j]).pos)
                                                  + ")");
                break;
            }
        }
    }
}

const Name &bindingName(const Binding &b) {
    return b.name;
}

void checkActionDecl(CheckContext &ctx, const ActionDecl &action, const Scope &scope) {
    checkUniqueNames(ctx, action.actuals, bindingName, "parameter");
    for (const Binding &b : action.actuals)
        checkExpr(ctx, b.value, scope);
    if (action.className.text.empty())
        return; // its class could not be read: reported by the parser
    const ClassDecl *found = ctx.classOf(action);
    if (!found) {
        ctx.error(action.className.pos, "unknown class '" + action.className.text + "'");
        return;
    }
    const ClassDecl &cls = *found;
    for (const Binding &b : action.actuals)
        if (!cls.hasParam(b.name.text))
            ctx.error(b.name.pos,
                      "class '" + cls.name.text + "' has no parameter '" + b.name.text + "'");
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

void checkRules(CheckContext &ctx,
                const std::vector<Rule> &rules,
                const Scope &scope,
                EffectPlace place) {
    for (const Rule &r : rules) {
        checkExpr(ctx, r.when, scope);
        checkEffects(ctx, r.then, scope, place);
    }
    checkUniqueNames(
        ctx, rules, [](const Rule &r) -> const Name & { return r.name; }, "rule");
}

void checkClass(CheckContext &ctx, const ClassDecl &cls) {
    Scope scope{&cls, nullptr, nullptr};
    checkUniqueNames(
        ctx, cls.params, [](const Name &n) -> const Name & { return n; }, "parameter");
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

    declare(ctx, ctx.localActions[&cls], cls.actions, "action");
    declare(ctx, ctx.localSyncs[&cls], cls.syncs, "sync");
    for (const ActionDecl &a : cls.actions)
        checkActionDecl(ctx, a, scope);
}

// A composite class whose body uses itself, directly or through others (language.md §5):
// the uses are taken in file order, and the one that closes a cycle is reported at its
// `(`, once; a later use that only closes the same classes' cycle again adds nothing.
void checkRecursion(CheckContext &ctx) {
    struct Use {
        SourcePos pos;
        const ClassDecl *from;
        const ClassDecl *to;
    };
    std::vector<Use> uses;
    for (const ClassDecl &cls : ctx.program.classes) {
        if (!cls.body)
            continue;
        const auto &locals = ctx.localActions[&cls];
        std::vector<const Node *> todo{&*cls.body};
        while (!todo.empty()) {
            const Node *n = todo.back();
            todo.pop_back();
            if (n->kind == NodeKind::Act) {
                auto it = locals.find(n->name.text);
                if (it != locals.end())
                    if (const ClassDecl *used = ctx.classOf(*it->second.decl))
                        if (used->kind == ClassKind::Composite)
                            uses.push_back({n->pos, &cls, used});
            }
            for (const Node &child : n->children)
                todo.push_back(&child);
        }
    }
    std::stable_sort(uses.begin(), uses.end(),
                     [](const Use &a, const Use &b) { return a.pos < b.pos; });
    std::unordered_map<const ClassDecl *, std::vector<const ClassDecl *>> edges;
    // The classes on a path from `from` to `to` along the uses taken so far, or none.
    auto pathBetween = [&](const ClassDecl *from, const ClassDecl *to) {
        std::unordered_map<const ClassDecl *, const ClassDecl *> cameFrom{{from, nullptr}};
        std::vector<const ClassDecl *> todo{from};
        while (!todo.empty()) {
            const ClassDecl *c = todo.back();
            todo.pop_back();
            if (c == to) {
                std::vector<const ClassDecl *> path;
                for (const ClassDecl *at = to; at; at = cameFrom[at])
                    path.insert(path.begin(), at);
                return path;
            }
            for (const ClassDecl *next : edges[c])
                if (cameFrom.emplace(next, c).second)
                    todo.push_back(next);
        }
        return std::vector<const ClassDecl *>{};
    };
    std::set<std::set<const ClassDecl *>> reported;
    for (const Use &use : uses) {
        std::vector<const ClassDecl *> back = pathBetween(use.to, use.from);
        edges[use.from].push_back(use.to);
        if (back.empty())
            continue;
        std::set<const ClassDecl *> members(back.begin(), back.end());
        if (!reported.insert(members).second)
            continue;
        std::string cycle = use.from->name.text;
        for (const ClassDecl *c : back)
            cycle += " -> " + c->name.text;
        ctx.error(use.pos, "composite class '" + use.from->name.text + "' uses itself: " + cycle);
    }
}

template<class Decl>
void warnUnusedIn(CheckContext &ctx,
                  const Table<Decl> &table,
                  const std::string &what,
                  const std::string &note = {}) {
    for (const auto &[name, entry] : table)
        if (!entry.used)
            ctx.warning(entry.decl->name.pos,
                        "unused " + what + " '" + entry.decl->name.text + "'" + note);
}

void warnUnused(CheckContext &ctx) {
    warnUnusedIn(ctx, ctx.classes, "class");
    for (const auto &[cls, table] : ctx.localActions)
        warnUnusedIn(ctx, table, "action", " (class '" + cls->name.text + "' never runs it)");
    for (const auto &[cls, table] : ctx.localSyncs)
        warnUnusedIn(ctx, table, "sync");
    if (ctx.program.plan) // without a plan, "no plan" says it all
        warnUnusedIn(ctx, ctx.actions, "action");
    warnUnusedIn(ctx, ctx.conditions, "condition");
    warnUnusedIn(ctx, ctx.events, "event");
    warnUnusedIn(ctx, ctx.syncs, "sync");
}

} // namespace

Diagnostics check(const Program &program, CheckOptions options) {
    CheckContext ctx(program);
    declare(ctx, ctx.relations, program.relations, "relation");
    declare(ctx, ctx.events, program.events, "event");
    declare(ctx, ctx.conditions, program.conditions, "condition");
    declare(ctx, ctx.classes, program.classes, "class");
    declare(ctx, ctx.actions, program.actions, "action");
    declare(ctx, ctx.syncs, program.syncs, "sync");

    // A condition may name parameters; which exist is checked where it is used.
    Scope conditionScope{nullptr, nullptr, nullptr, nullptr, true};
    for (const ConditionDecl &c : program.conditions)
        checkExpr(ctx, c.expr, conditionScope);
    for (const ClassDecl &cls : program.classes)
        checkClass(ctx, cls);
    checkRecursion(ctx);

    const PlanDecl *plan = program.plan ? &*program.plan : nullptr;
    Scope planScope{nullptr, plan, &ctx.actions, &ctx.syncs};
    for (const ActionDecl &a : program.actions)
        checkActionDecl(ctx, a, planScope);
    checkRules(ctx, program.rules, planScope, EffectPlace::PlanRule);

    for (const ClassDecl &cls : program.classes) {
        if (!cls.body || cls.kind != ClassKind::Composite)
            continue;
        Scope body{&cls, nullptr, &ctx.localActions[&cls], &ctx.localSyncs[&cls]};
        checkTerm(ctx, *cls.body, body);
    }
    if (plan) {
        Scope constants{nullptr, nullptr, &ctx.actions};
        for (const Binding &b : plan->params)
            checkExpr(ctx, b.value, constants);
        checkUniqueNames(ctx, plan->params, bindingName, "parameter");
        checkTerm(ctx, plan->body, planScope);
    } else {
        bool empty = program.classes.empty() && program.actions.empty() && program.relations.empty()
                     && program.events.empty() && program.conditions.empty()
                     && program.syncs.empty() && program.rules.empty() && !program.header;
        ctx.error({1, 1}, empty ? "empty file: no plan (a file holds one (plan NAME ...))"
                                : "no plan (a file holds one (plan NAME (params ...) (seq ...)))");
    }
    // A checkpoint's term has lost what already ran: nothing in it is "unused".
    if (options.warnUnused && !program.isCheckpoint())
        warnUnused(ctx);
    sortByPlace(ctx.diagnostics);
    return std::move(ctx.diagnostics);
}

} // namespace yalta::lang
