#include "lang/check_context.h"
#include "lang/sync_graph.h"

#include <unordered_map>

namespace yalta::lang::detail {

namespace {

ActType actTypeFor(ClassKind kind) {
    switch (kind) {
    case ClassKind::Atomic:
        return ActType::Atom;
    case ClassKind::Continuous:
        return ActType::Cont;
    case ClassKind::Composite:
        return ActType::Comp;
    }
    return ActType::Atom;
}

// Whether a term can run to its end without waiting for any reply: the body of a loop
// that can is an instantaneous loop (language.md §5 warning).
bool completesWithoutWaiting(const Node &node) {
    switch (node.kind) {
    case NodeKind::Nothing:
        return true;
    case NodeKind::Act:
    case NodeKind::React:
    case NodeKind::Alt:
        return false;
    case NodeKind::Seq:
    case NodeKind::Par:
        for (const Node &child : node.children)
            if (!completesWithoutWaiting(child))
                return false;
        return true;
    case NodeKind::Cond:
        // Only a first branch under `T` runs without asking a condition first.
        return !node.guards.empty() && node.guards.front().isOtherwise()
               && completesWithoutWaiting(node.children.front());
    case NodeKind::Tq:
        return false; // a loop on a condition waits for its answer; one on T never ends
    }
    return false;
}

// Checks one plan term (the main plan's, or a composite class's body) against its scope.
// In a checkpoint, a composite body inlined in the term keeps its class's scope (its
// actions named by path, `cm.go`): `prefix` is then "cm.".
class TermChecker {
public:
    TermChecker(CheckContext &ctx, const Scope &scope, std::string prefix = {})
        : m_ctx(ctx)
        , m_scope(scope)
        , m_prefix(std::move(prefix)) {}

    void run(const Node &root) { visit(root); }

private:
    void visit(const Node &node);
    // A checkpoint's (seq BODY (act ActComp a final)): BODY is checked in a's class.
    bool runningBody(const Node &node);
    void act(const Node &node);
    void guard(const Guard &guard);
    void par(const Node &node);
    Entry<ActionDecl> *resolve(const Node &node);
    void collectNestedActs(const Node &node,
                           std::unordered_map<std::string_view, const char *> &where,
                           bool insideNested);

    CheckContext &m_ctx;
    const Scope &m_scope;
    std::string m_prefix;
    std::unordered_map<std::string_view, SourcePos> m_altNumbers;
    std::unordered_map<const SyncDecl *, SourcePos> m_syncUse; // the par that has each graph
};

bool TermChecker::runningBody(const Node &node) {
    if (!m_ctx.program.isCheckpoint() || node.kind != NodeKind::Seq || node.children.size() != 2)
        return false;
    const Node &owner = node.children[1];
    if (owner.kind != NodeKind::Act || owner.state != State::Final)
        return false;
    act(owner);
    Entry<ActionDecl> *entry = resolve(owner);
    const ClassDecl *cls = entry ? m_ctx.classOf(*entry->decl) : nullptr;
    if (!cls || cls->kind != ClassKind::Composite)
        return true; // act() has said what is wrong
    Scope body{cls, nullptr, &m_ctx.localActions[cls], &m_ctx.localSyncs[cls]};
    TermChecker(m_ctx, body, owner.name.text + ".").run(node.children[0]);
    return true;
}

void TermChecker::visit(const Node &node) {
    if (runningBody(node))
        return;
    switch (node.kind) {
    case NodeKind::Act:
        act(node);
        break;
    case NodeKind::React: {
        auto it = m_ctx.events.find(node.name.text);
        if (it == m_ctx.events.end())
            m_ctx.error(node.name.pos, "unknown event '" + node.name.text + "'");
        else
            it->second.used = true;
        break;
    }
    case NodeKind::Alt: {
        auto [it, fresh] = m_altNumbers.emplace(node.name.text, node.name.pos);
        // A checkpoint's running loop stands twice, (seq ITERATION (tq c BODY)): an
        // alternative of its body appears in both (semantics.md §10).
        if (!fresh && !m_ctx.program.isCheckpoint())
            m_ctx.error(node.name.pos, "duplicate alternative number '" + node.name.text + "' in "
                                           + m_scope.describe() + " (first at "
                                           + lineRef(it->second) + ")");
        break;
    }
    case NodeKind::Cond: {
        bool afterOtherwise = false;
        for (const Guard &g : node.guards) {
            if (afterOtherwise)
                m_ctx.warning(g.pos, "branch after (condition T) can never run");
            guard(g);
            afterOtherwise = afterOtherwise || g.isOtherwise();
        }
        break;
    }
    case NodeKind::Tq:
        guard(node.guards.front());
        if (completesWithoutWaiting(node.children.front()))
            m_ctx.warning(node.pos, "instantaneous loop: the body of this tq can complete "
                                    "without waiting for anything");
        break;
    case NodeKind::Par:
        par(node);
        break;
    case NodeKind::Seq:
    case NodeKind::Nothing:
        break;
    }
    for (const Node &child : node.children)
        visit(child);
}

// In a checkpoint, `cm.go` names instance go of the class of composite instance cm.
Entry<ActionDecl> *TermChecker::resolve(const Node &node) {
    std::string_view path = node.name.text;
    if (!m_prefix.empty() && path.substr(0, m_prefix.size()) == m_prefix)
        path.remove_prefix(m_prefix.size());
    std::size_t dot = path.find('.');
    auto first = m_scope.actions->find(path.substr(0, dot));
    if (first == m_scope.actions->end())
        return nullptr;
    Entry<ActionDecl> *entry = &first->second;
    while (dot != std::string::npos && m_ctx.program.isCheckpoint()) {
        std::size_t next = path.find('.', dot + 1);
        const ClassDecl *cls = m_ctx.classOf(*entry->decl);
        if (!cls)
            return nullptr;
        auto locals = m_ctx.localActions.find(cls);
        if (locals == m_ctx.localActions.end())
            return nullptr;
        auto inner = locals->second.find(
            path.substr(dot + 1, next == std::string::npos ? std::string::npos : next - dot - 1));
        if (inner == locals->second.end())
            return nullptr;
        entry = &inner->second;
        dot = next;
    }
    return dot == std::string::npos ? entry : nullptr;
}

void TermChecker::act(const Node &node) {
    Entry<ActionDecl> *entry = resolve(node);
    if (!entry) {
        m_ctx.error(node.name.pos, "unknown action '" + node.name.text + "'");
        return;
    }
    entry->used = true;
    // In a checkpoint an expanded body may name the instances of a class twice (two
    // copies running); the full paths differ, so the first-use check keys on the path.
    if (entry->firstRun.known() && !m_ctx.program.isCheckpoint())
        m_ctx.error(node.name.pos, "action '" + node.name.text + "' used more than once in "
                                       + m_scope.describe() + " (first at "
                                       + lineRef(entry->firstRun) + "); each occurrence needs "
                                       + "its own instance");
    else if (!entry->firstRun.known())
        entry->firstRun = node.name.pos;
    const ClassDecl *cls = m_ctx.classOf(*entry->decl);
    if (cls && cls->kind && actTypeFor(*cls->kind) != node.actType)
        m_ctx.error(node.pos, std::string(actTypeName(node.actType)) + " disagrees with class '"
                                  + cls->name.text + "' of kind " + classKindName(*cls->kind)
                                  + " (write " + actTypeName(actTypeFor(*cls->kind)) + ")");
}

void TermChecker::guard(const Guard &g) {
    if (g.isOtherwise())
        return;
    auto it = m_ctx.conditions.find(g.condition.text);
    if (it == m_ctx.conditions.end()) {
        m_ctx.error(g.condition.pos, "unknown condition '" + g.condition.text + "'");
        return;
    }
    it->second.used = true;
    std::vector<const Expr *> params;
    collectParams(it->second.decl->expr, params);
    for (const Expr *param : params) {
        if (!m_scope.hasParam(param->text)) {
            m_ctx.error(g.condition.pos, "condition '" + g.condition.text + "' names parameter '"
                                             + param->text + "', which " + m_scope.describe()
                                             + " does not have");
            break;
        }
    }
}

void TermChecker::collectNestedActs(const Node &node,
                                    std::unordered_map<std::string_view, const char *> &where,
                                    bool insideNested) {
    for (const Node &child : node.children) {
        if (child.kind == NodeKind::Act) {
            if (insideNested)
                where.emplace(child.name.text,
                              "lies inside a nested par (which has its own graph)");
            if (Entry<ActionDecl> *entry = resolve(child)) {
                const ClassDecl *cls = m_ctx.classOf(*entry->decl);
                auto locals = cls ? m_ctx.localActions.find(cls) : m_ctx.localActions.end();
                if (locals != m_ctx.localActions.end())
                    for (const auto &[local, localDecl] : locals->second)
                        where.emplace(local, "lies inside a composite body (which has its own "
                                             "graphs)");
            }
        }
        collectNestedActs(child, where, insideNested || child.kind == NodeKind::Par);
    }
}

void TermChecker::par(const Node &node) {
    const SyncDecl *rules = nullptr;
    if (node.name.text != "none") {
        auto it = m_scope.syncs->find(node.name.text);
        if (it == m_scope.syncs->end()) {
            m_ctx.error(node.name.pos, m_scope.owner
                                           ? "class '" + m_scope.owner->name.text
                                                 + "' declares no sync '" + node.name.text + "'"
                                           : "unknown sync graph '" + node.name.text + "'");
            return;
        }
        it->second.used = true;
        rules = it->second.decl;
        auto [use, fresh] = m_syncUse.emplace(rules, node.pos);
        // In a checkpoint a running loop stands twice, its iteration and the loop itself.
        if (!fresh && !m_ctx.program.isCheckpoint()) {
            m_ctx.error(node.name.pos, "sync '" + node.name.text
                                           + "' already belongs to the par at "
                                           + lineRef(use->second)
                                           + " (each par has its own synchronisation graph)");
            return;
        }
    }
    // A running par of a checkpoint has its graph in the context (semantics.md §8): its
    // rules may name actions that have ended and left the term.
    if (m_ctx.program.isCheckpoint() && node.state == State::Exec)
        return;
    SyncGraph graph = SyncGraph::build(node, rules, m_prefix);
    if (!graph.unresolvedRules().empty()) {
        std::unordered_map<std::string_view, const char *> where;
        collectNestedActs(node, where, false);
        for (const SyncRule *rule : graph.unresolvedRules()) {
            for (const Name *name : {&rule->first, &rule->second}) {
                if (graph.find(name->text) >= 0)
                    continue;
                auto it = where.find(name->text);
                std::string reason = it != where.end() ? it->second
                                     : m_scope.actions->count(name->text)
                                         ? "is not in the branches of this par"
                                         : "is not a declared action";
                m_ctx.error(name->pos, "sync '" + rules->name.text + "': '" + name->text + "' "
                                           + reason + " (par at " + lineRef(node.pos) + ")");
            }
        }
    }
    for (const SyncGraph::WithPair &pair : graph.withPairs()) {
        for (int v : {pair.first, pair.second}) {
            if (graph.vertex(v).conditional) {
                m_ctx.warning(pair.rule->pos,
                              "with rule: '" + graph.name(v)
                                  + "' sits in a cond or alt branch and may never run, leaving "
                                    "its partner waiting");
                break;
            }
        }
    }
    if (std::optional<SyncGraph::Deadlock> deadlock = graph.findDeadlock())
        m_ctx.error(node.pos, deadlock->description);
}

} // namespace

void checkTerm(CheckContext &ctx, const Node &root, const Scope &scope) {
    TermChecker(ctx, scope).run(root);
}

} // namespace yalta::lang::detail
