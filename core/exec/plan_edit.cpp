// Online modification of a running plan (semantics.md §9, report §2.1.4): an edit may
// touch only nodes that have not left pending; the graphs of the running pars that
// contain it are recomputed, and the actions they hold delayed check again.

#include "exec/act_runner.h"
#include "exec/machine.h"
#include "lang/checker.h"

#include <charconv>

namespace yalta::exec::detail {

namespace {

// The node with stable id `id` ("0", "0.2.1") under root, and the nodes on the way.
template<class NodeT>
NodeT *findById(NodeT &root, const std::string &id, std::vector<NodeT *> *path = nullptr) {
    if (id.rfind(root.id, 0) != 0)
        return nullptr;
    NodeT *node = &root;
    std::size_t at = root.id.size();
    while (at < id.size()) {
        if (id[at] != '.')
            return nullptr;
        std::size_t index = 0;
        auto [end, ec] = std::from_chars(id.data() + at + 1, id.data() + id.size(), index);
        if (ec != std::errc() || index >= node->children.size())
            return nullptr;
        if (path)
            path->push_back(node);
        node = &node->children[index];
        at = static_cast<std::size_t>(end - id.data());
    }
    return node;
}

EditVerdict refused(std::string node, NodeStatus status, std::string reason) {
    return {false, std::move(node), status, std::move(reason)};
}

} // namespace

EditVerdict Machine::verifyEdit(const PlanEdit &edit) const {
    if (!m_program.plan)
        return refused(edit.nodeId, NodeStatus::Pending, "there is no plan");
    if (m_completed)
        return refused(edit.nodeId, NodeStatus::Done, "the plan has completed");
    // A resumed term is residual: its shape no longer follows the ids, and its running
    // pars' graphs come from the checkpoint, not from the term an edit would rebuild.
    if (m_resumed)
        return refused(edit.nodeId, status(edit.nodeId),
                       "a run resumed from a checkpoint takes no online edit (edit the plan "
                       "and run it again)");
    const lang::Node *target = findById(m_program.plan->body, edit.nodeId);
    if (!target)
        return refused(edit.nodeId, NodeStatus::Pending, "no node " + edit.nodeId + " in the plan");
    // Every node it would replace must still be pending (executed, executing or waiting
    // nodes cannot change).
    std::vector<const lang::Node *> todo{target};
    while (!todo.empty()) {
        const lang::Node *n = todo.back();
        todo.pop_back();
        NodeStatus s = status(n->id);
        if (s != NodeStatus::Pending)
            return refused(n->id, s,
                           "node " + n->id + " is " + statusName(s)
                               + ": only the pending parts of a running plan can change");
        for (const lang::Node &child : n->children)
            todo.push_back(&child);
    }
    // The edited plan must pass the checker, its deadlock check included.
    lang::Program edited = m_program;
    lang::Node *slot = findById(edited.plan->body, edit.nodeId);
    *slot = edit.replacement;
    lang::assignIds(*slot, edit.nodeId);
    for (const lang::Diagnostic &d : lang::check(edited))
        if (d.severity == lang::Severity::Error)
            return refused(edit.nodeId, NodeStatus::Pending,
                           "the edited plan does not check: " + d.message);
    return {true, edit.nodeId, NodeStatus::Pending, {}};
}

EditVerdict Machine::applyEdit(const PlanEdit &edit) {
    EditVerdict verdict = verifyEdit(edit);
    if (!verdict.accepted)
        return verdict;
    std::vector<lang::Node *> ancestors;
    lang::Node *target = findById(m_program.plan->body, edit.nodeId, &ancestors);
    // The nodes after the edit change places: from now on the statuses go by id.
    m_status.keepById();
    *target = edit.replacement;
    lang::assignIds(*target, edit.nodeId);
    // Only the graphs of the running pars that contain the edit are recomputed.
    for (lang::Node *node : ancestors) {
        auto running = m_runningPars.find(node);
        if (running == m_runningPars.end())
            continue;
        ParState &par = *running->second.state;
        const GraphRuntime &old = par.runtime;
        std::vector<std::string> left;
        for (std::size_t v = 0; v < old.graph().size(); ++v)
            if (!old.inGraph(static_cast<int>(v)))
                left.push_back(old.graph().name(static_cast<int>(v)));
        std::vector<std::pair<std::string, ActRunner *>> armed;
        for (const auto &[v, runner] : par.armed)
            armed.emplace_back(old.graph().name(v), runner);
        ++par.graphNumber;
        par.runtime = GraphRuntime(lang::SyncGraph::build(
            *node, lang::syncRulesOf(m_program, *node, running->second.owner)));
        for (const std::string &name : left)
            par.runtime.remove(par.runtime.vertexOf(name));
        par.armed.clear();
        par.armedIn.clear();
        for (const auto &[name, runner] : armed) {
            int v = par.runtime.vertexOf(name);
            if (v >= 0 && par.runtime.inGraph(v)) {
                par.armed[v] = runner;
                ++par.armedIn[par.runtime.group(v)];
            }
        }
        std::vector<ActRunner *> delayed = std::move(par.delayed);
        par.delayed.clear();
        for (ActRunner *runner : delayed)
            if (runner->isDelayed())
                runner->recheck(); // in the next reaction, against the new graph
    }
    return verdict;
}

} // namespace yalta::exec::detail
