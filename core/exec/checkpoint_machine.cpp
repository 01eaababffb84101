// Checkpoints (semantics.md §8): the machine's side. Writing prints the residual term
// with its states and the context beside it; resuming rewrites the residual term's node
// ids back to the original ones and rebuilds the runners in their states. The shape of
// `(checkpoint ...)` is documented in docs/decisions.md.

#include "exec/act_runner.h"
#include "exec/choice_runners.h"
#include "exec/machine.h"
#include "exec/sexpr_codec.h"

#include <algorithm>

namespace yalta::exec::detail {

using lang::SExpr;

namespace {

// Pre-order, as lang::assignIds numbers them; iterative, for deep plans.
template<class NodeT, class Visit>
void eachNode(NodeT &root, Visit visit) {
    std::vector<NodeT *> todo{&root};
    while (!todo.empty()) {
        NodeT *node = todo.back();
        todo.pop_back();
        visit(*node);
        for (auto it = node->children.rbegin(); it != node->children.rend(); ++it)
            todo.push_back(&*it);
    }
}

template<class Map>
SExpr sortedPairs(const char *head, const Map &table, SExpr (*value)(typename Map::mapped_type)) {
    std::vector<std::pair<std::string, typename Map::mapped_type>> rows(table.begin(), table.end());
    std::sort(rows.begin(), rows.end());
    std::vector<SExpr> items;
    for (const auto &[id, v] : rows)
        items.push_back(listExpr({stringExpr(id), value(v)}));
    return formExpr(head, std::move(items));
}

std::string nodePlace(const lang::Node &node) {
    return std::to_string(node.pos.line) + ":" + std::to_string(node.pos.column) + ": ";
}

} // namespace

// --- Runner defaults

lang::Node Runner::residual(CheckpointOut &) const {
    return pendingTerm(m_node, m_frame);
}

void Runner::restore(CheckpointIn &) {
    begin();
}

lang::Node pendingTerm(const lang::Node &node, const Frame &frame) {
    lang::Node copy = node;
    bool rename = !frame.namesArePaths && !frame.pathPrefix.empty();
    if (frame.idPrefix.empty() && !rename)
        return copy;
    eachNode(copy, [&](lang::Node &n) {
        n.id = frame.idPrefix + n.id;
        if (rename && (n.kind == lang::NodeKind::Act || n.kind == lang::NodeKind::Alt))
            n.name.text = frame.pathPrefix + n.name.text;
    });
    return copy;
}

RunnerPtr residualRunner(
    Machine &machine, const lang::Node &node, const Frame &frame, Runner *parent, TermKey key) {
    if (node.kind == lang::NodeKind::Seq && node.id == kNoNode && node.children.size() == 2) {
        const lang::Node &owner = node.children[1];
        if (owner.kind == lang::NodeKind::Act && owner.state == lang::State::Final) {
            auto runner = makeRunnerOf<ActRunner>(machine, owner, frame, parent, std::move(key));
            runner->restoreRunningBody(node.children[0]);
            return runner;
        }
        if (owner.kind == lang::NodeKind::Tq) {
            auto runner = makeRunnerOf<TqRunner>(machine, owner, frame, parent, std::move(key));
            runner->restoreRunningIteration(node.children[0]);
            return runner;
        }
    }
    return makeRunner(machine, node, frame, parent, std::move(key));
}

// --- ParamReader

SExpr ParamReader::toExpr() const {
    std::vector<SExpr> paths;
    for (const std::string &p : m_paths)
        paths.push_back(stringExpr(p));
    std::vector<SExpr> values;
    for (const std::string &p : m_paths) {
        auto it = m_values.find(p);
        if (it != m_values.end())
            values.push_back(listExpr({stringExpr(p), valueExpr(it->second)}));
    }
    return formExpr("read",
                    {formExpr("paths", std::move(paths)), formExpr("values", std::move(values))});
}

void ParamReader::restore(const SExpr *read, CheckpointIn &in) {
    reset();
    if (!read)
        return;
    for (std::size_t i = 1; i < read->items.size(); ++i) {
        const SExpr &part = read->items[i];
        if (isForm(part, "paths")) {
            for (std::size_t k = 1; k < part.items.size(); ++k) {
                Result<std::string> path = atomText(part.items[k], "a data path");
                if (!path)
                    return in.fail(path.error());
                m_paths.push_back(path.value());
            }
        } else if (isForm(part, "values")) {
            for (std::size_t k = 1; k < part.items.size(); ++k) {
                const SExpr &pair = part.items[k];
                if (pair.kind != SExpr::Kind::List || pair.items.size() != 2)
                    return in.fail(placeOf(pair) + "expected (PATH VALUE)");
                Result<std::string> path = atomText(pair.items[0], "a data path");
                if (!path)
                    return in.fail(path.error());
                Result<expr::Value> value = valueFromExpr(pair.items[1]);
                if (!value)
                    return in.fail(value.error());
                m_values[path.value()] = value.value();
            }
        } else {
            return in.fail(placeOf(part) + "expected (paths ...) or (values ...)");
        }
    }
    for (const auto &[path, value] : m_values)
        if (std::find(m_paths.begin(), m_paths.end(), path) == m_paths.end())
            return in.fail(placeOf(*read) + "a value for *" + path + ", which is not read here");
}

// --- Machine

lang::Program Machine::checkpoint(std::vector<SExpr> extra) const {
    lang::Program out = m_program;
    if (!out.plan)
        return out;
    CheckpointOut context;
    if (m_completed) {
        lang::Node nothing;
        nothing.kind = lang::NodeKind::Nothing;
        nothing.id = kNoNode;
        out.plan->body = lang::Node::seq({nothing});
        out.plan->body.id = m_program.plan->body.id;
    } else if (m_root) {
        out.plan->body = m_root->residual(context);
    }
    std::vector<SExpr> items{formExpr("step", {numberExpr(static_cast<double>(m_reactionNumber))})};
    for (SExpr &item : extra)
        items.push_back(std::move(item));
    if (m_completed)
        items.push_back(formExpr("completed"));
    items.push_back(formExpr("ask-order", {numberExpr(static_cast<double>(m_askOrder))}));
    std::vector<SExpr> ids;
    eachNode(out.plan->body, [&](const lang::Node &n) { ids.push_back(stringExpr(n.id)); });
    items.push_back(formExpr("ids", std::move(ids)));
    items.push_back(sortedPairs("status", m_status.all(),
                                [](NodeStatus s) { return symbolExpr(statusName(s)); }));
    items.push_back(sortedPairs("loops", m_iterations,
                                [](int n) { return numberExpr(static_cast<double>(n)); }));
    std::vector<SExpr> gamma;
    for (const std::string &path : m_planGamma)
        gamma.push_back(stringExpr(path));
    items.push_back(formExpr("gamma", std::move(gamma)));
    for (SExpr &item : std::move(context).items())
        items.push_back(std::move(item));
    lang::Checkpoint checkpoint;
    checkpoint.items = std::move(items);
    out.checkpoint = std::move(checkpoint);
    return out;
}

Status Machine::restore(bool recovery) {
    if (!m_program.checkpoint || !m_program.plan)
        return Status::failure("the program is no checkpoint");
    Result<CheckpointIn> read = CheckpointIn::read(*m_program.checkpoint);
    if (!read)
        return Status::failure(read.error());
    CheckpointIn in = std::move(read).value();
    in.recovery = recovery;
    std::vector<lang::Node *> nodes;
    eachNode(m_program.plan->body, [&](lang::Node &n) { nodes.push_back(&n); });
    if (nodes.size() != in.ids().size())
        return Status::failure(nodePlace(m_program.plan->body) + "the checkpoint lists "
                               + std::to_string(in.ids().size()) + " node ids for the "
                               + std::to_string(nodes.size()) + " nodes of the plan term");
    // A restored run's places do not hold: the residual term is not the plan's.
    m_status.keepById();
    for (std::size_t i = 0; i < nodes.size(); ++i)
        nodes[i]->id = in.ids()[i];
    m_resumed = true;
    m_reactionNumber = in.step();
    m_askOrder = in.askOrder();
    for (const auto &[id, status] : in.statuses())
        m_status.byId()[id] = status;
    for (const auto &[id, count] : in.loops())
        m_iterations[id] = count;
    if (in.completed()) {
        m_completed = true;
        return succeeded();
    }
    if (m_reactionNumber == 0)
        return succeeded(); // written before the first reaction: the plan starts afresh
    for (const std::string &path : in.planGamma())
        launched(nullptr, path);
    m_current = &m_restored;
    Frame root;
    root.scope = m_planScope;
    root.actions = &m_planActions;
    m_root = residualRunner(*this, m_program.plan->body, root, nullptr, TermKey{});
    m_root->restore(in);
    m_current = nullptr;
    // The runners' constructors announce a status of their own (a cond is running when
    // made): the table written is the truth at the boundary.
    m_status.byId().clear();
    for (const auto &[id, status] : in.statuses())
        m_status.byId()[id] = status;
    if (in.error())
        return Status::failure(*in.error());
    return succeeded();
}

} // namespace yalta::exec::detail
