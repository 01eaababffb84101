#include "editor/commands/move_node_command.h"

#include "editor/commands/node_path.h"
#include "editor/commands/term_insertion.h"
#include "editor/commands/term_move.h"
#include "editor/commands/term_scope.h"
#include "lang/sync_graph.h"

#include <QCoreApplication>
#include <map>
#include <set>

namespace yalta::editor::commands {

namespace {

// A rule by its graph and its place there.
using RuleKey = std::pair<std::string, std::size_t>;

// What the sync rules of a term's pars mean: the rules that join two actions of their
// own par's graph, and the graphs that can deadlock (language.md §5), by name.
struct RuleReading {
    std::set<RuleKey> held;
    std::map<std::string, std::string> deadlocks;
};

void readRules(const lang::Program &program,
               const lang::ClassDecl *owner,
               const lang::Node &node,
               RuleReading &reading) {
    if (node.kind == lang::NodeKind::Par)
        if (const lang::SyncDecl *rules = lang::syncRulesOf(program, node, owner)) {
            const lang::SyncGraph graph = lang::SyncGraph::build(node, rules);
            for (std::size_t i = 0; i < rules->rules.size(); ++i)
                if (graph.find(rules->rules[i].first.text) >= 0
                    && graph.find(rules->rules[i].second.text) >= 0)
                    reading.held.emplace(rules->name.text, i);
            if (const std::optional<lang::SyncGraph::Deadlock> deadlock = graph.findDeadlock())
                reading.deadlocks.emplace(rules->name.text, deadlock->description);
        }
    for (const lang::Node &child : node.children)
        readRules(program, owner, child, reading);
}

std::string
describeRule(const lang::Program &program, const std::string &scope, const RuleKey &key) {
    const lang::SyncDecl *decl = findSyncIn(program, scope, key.first);
    const lang::SyncRule &rule = decl->rules[key.second];
    return std::string("(") + (rule.kind == lang::SyncKind::Before ? "before " : "with ")
           + rule.first.text + ' ' + rule.second.text + ") of " + key.first;
}

} // namespace

MoveNodeCommand::MoveNodeCommand(PlanDocument *document, std::string nodeId, InsertionTarget target)
    : PlanCommand(document, QCoreApplication::translate("commands", "Move"))
    , m_nodeId(std::move(nodeId))
    , m_target(std::move(target)) {
    const std::optional<ChildPlace> place = placeOf(m_nodeId);
    m_scopeId = commonAncestor(place ? place->parentId : m_nodeId, m_target.containerId);
}

Status MoveNodeCommand::check(const lang::Program &program,
                              const std::string &nodeId,
                              const InsertionTarget &target) {
    const std::string scope = scopeOf(nodeId);
    if (scopeOf(target.containerId) != scope)
        return Status::failure("a node moves within its own plan or class body");
    const AddressedTerm term(program, scope);
    if (!term.root())
        return Status::failure(scope.empty() ? "the document has no plan"
                                             : "the class " + scope + " has no body");
    const lang::Node &body = *term.root();
    if (Status movable = checkMove(body, nodeId, target); !movable.ok())
        return movable;
    // The rules that hold now must still hold: try the move on a copy.
    const lang::ClassDecl *owner = scopeOwner(program, scope);
    RuleReading before, after;
    readRules(program, owner, body, before);
    lang::Node moved = body;
    applyMove(moved, nodeId, target, newBranchGuard(program));
    lang::assignIds(moved, body.id);
    readRules(program, owner, moved, after);
    for (const RuleKey &rule : before.held)
        if (!after.held.contains(rule))
            return Status::failure("the move would take an action of "
                                   + describeRule(program, scope, rule)
                                   + " out of that par: remove the rule first");
    for (const auto &[sync, cycle] : after.deadlocks)
        if (!before.deadlocks.contains(sync))
            return Status::failure("the move would let the rules of " + sync + " deadlock (" + cycle
                                   + ")");
    return succeeded();
}

void MoveNodeCommand::redo() {
    if (!applies(check(program(), m_nodeId, m_target).ok() && node(m_scopeId)))
        return;
    m_before = *node(m_scopeId);
    const lang::Guard guard = newBranchGuard(program());
    editTerm(m_scopeId, [this, &guard](lang::Node &scope) {
        m_movedId = applyMove(scope, m_nodeId, m_target, guard);
    });
}

void MoveNodeCommand::undo() {
    editTerm(m_scopeId, [this](lang::Node &scope) { scope = *m_before; });
}

} // namespace yalta::editor::commands
