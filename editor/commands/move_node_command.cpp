#include "editor/commands/move_node_command.h"

#include "editor/commands/node_path.h"
#include "editor/commands/term_insertion.h"
#include "editor/commands/term_move.h"
#include "lang/sync_graph.h"

#include <QCoreApplication>
#include <set>

namespace yalta::editor::commands {

namespace {

// A rule by its graph and its place there.
using RuleKey = std::pair<std::string, std::size_t>;

// The rules of the term's pars that join two actions of their own par's graph.
void collectHeldRules(const lang::Program &program,
                      const lang::Node &node,
                      std::set<RuleKey> &held) {
    if (node.kind == lang::NodeKind::Par)
        if (const lang::SyncDecl *rules = lang::syncRulesOf(program, node, nullptr)) {
            const lang::SyncGraph graph = lang::SyncGraph::build(node, rules);
            for (std::size_t i = 0; i < rules->rules.size(); ++i)
                if (graph.find(rules->rules[i].first.text) >= 0
                    && graph.find(rules->rules[i].second.text) >= 0)
                    held.emplace(rules->name.text, i);
        }
    for (const lang::Node &child : node.children)
        collectHeldRules(program, child, held);
}

std::string describeRule(const lang::Program &program, const RuleKey &key) {
    const lang::SyncDecl *decl = program.findSync(key.first);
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
    if (!program.plan)
        return Status::failure("the document has no plan");
    const lang::Node &body = program.plan->body;
    if (Status movable = checkMove(body, nodeId, target); !movable.ok())
        return movable;
    // The rules that hold now must still hold: try the move on a copy.
    std::set<RuleKey> before, after;
    collectHeldRules(program, body, before);
    lang::Node moved = body;
    applyMove(moved, nodeId, target, newBranchGuard(program));
    lang::assignIds(moved, body.id);
    collectHeldRules(program, moved, after);
    for (const RuleKey &rule : before)
        if (!after.contains(rule))
            return Status::failure("the move would take an action of " + describeRule(program, rule)
                                   + " out of that par: remove the rule first");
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
