// Runners for the structural rules: nothing, Seq 1-2, Par 1-6 (and makeRunner).

#include "exec/act_runner.h"
#include "exec/choice_runners.h"
#include "exec/sexpr_codec.h"

#include <algorithm>
#include <unordered_map>

namespace yalta::exec::detail {

namespace {

// `nothing` reduces at once.
class NothingRunner : public Runner {
public:
    using Runner::Runner;
    void begin() override {
        m_machine.setStatus(*this, NodeStatus::Done);
        finish();
    }
};

// Seq 1/2: the head runs; when it reduces, the rest follows. A finished instruction's
// runner is freed, so that a long sequence costs only its current instruction.
class SeqRunner : public Runner {
public:
    using Runner::Runner;

    void begin() override {
        m_machine.setStatus(*this, NodeStatus::Running);
        advance();
    }
    void childFinished(Runner &) override {
        m_machine.bury(std::move(m_current));
        if (!m_starting)
            advance();
    }

    // (seq HEAD REST...): the running head, then the instructions not started.
    lang::Node residual(CheckpointOut &out) const override {
        lang::Node seq = lang::Node::seq();
        seq.pos = m_node.pos;
        seq.id = id();
        if (m_current)
            seq.children.push_back(m_current->residual(out));
        for (std::size_t i = m_next; i < m_node.children.size(); ++i)
            seq.children.push_back(pendingTerm(m_node.children[i], m_frame));
        for (const std::string &owner : m_alsoEnds)
            out.attribute(id(), formExpr("ends", {stringExpr(owner)}));
        return seq;
    }

    void restore(CheckpointIn &in) override {
        if (const lang::SExpr *ends = in.attribute(id(), "ends")) {
            for (std::size_t i = 1; i < ends->items.size(); ++i) {
                Result<std::string> owner = atomText(ends->items[i], "a node id");
                if (!owner)
                    return in.fail(owner.error());
                m_alsoEnds.push_back(owner.value());
            }
        }
        if (m_node.children.empty()) {
            begin();
            return;
        }
        m_next = 1;
        m_current = residualRunner(m_machine, m_node.children[0], m_frame, this, childKey(0));
        m_starting = true;
        m_current->restore(in);
        m_starting = false;
        if (!m_current)
            advance(); // the head ended while restoring (a hand-written checkpoint)
    }

private:
    // A loop, not recursion: a thousand instructions that reduce at once must not nest
    // a thousand calls.
    void advance() {
        while (m_next < m_node.children.size()) {
            std::uint32_t slot = static_cast<std::uint32_t>(m_next++);
            m_current = makeRunner(m_machine, m_node.children[slot], m_frame, this, childKey(slot));
            m_starting = true;
            m_current->begin();
            m_starting = false;
            if (m_current)
                return; // it runs on; childFinished continues
        }
        m_machine.setStatus(*this, NodeStatus::Done);
        for (const std::string &owner : m_alsoEnds)
            m_machine.setStatus(owner, NodeStatus::Done);
        finish();
    }

    std::size_t m_next = 0;
    RunnerPtr m_current;
    bool m_starting = false;
    // A checkpoint's branch of a cond or alt that chose it: they end with it.
    std::vector<std::string> m_alsoEnds;
};

// Par 1-6: begin -> exec pushes the par's graph and an empty γ; the branches run side by
// side; when the last one finishes, every continuous action of γ is stopped.
class ParRunner : public Runner {
public:
    ParRunner(Machine &machine, const lang::Node &node, Frame frame, Runner *parent, TermKey key)
        : Runner(machine, node, std::move(frame), parent, std::move(key))
        , m_state(lang::SyncGraph::build(node,
                                         machine.syncFor(node, m_frame.owner),
                                         m_frame.namesArePaths ? m_frame.pathPrefix : "")) {}

    ~ParRunner() override { m_machine.parEnded(&m_node); }

    void begin() override {
        m_machine.setStatus(*this, NodeStatus::Running);
        if (!m_frame.owner) // the main plan's pars: those an edit can reach
            m_machine.parStarted(&m_node, &m_state, m_frame.owner);
        Frame inner = m_frame;
        inner.graphPar = &m_state;
        inner.gammaPar = &m_state;
        for (std::size_t b = 0; b < m_node.children.size(); ++b)
            m_branches.push_back(makeRunner(m_machine, m_node.children[b], inner, this,
                                            childKey(static_cast<std::uint32_t>(b))));
        m_remaining = m_branches.size();
        m_starting = true;
        for (auto &branch : m_branches)
            branch->begin();
        m_starting = false;
        if (m_remaining == 0)
            complete();
    }
    void childFinished(Runner &) override {
        if (--m_remaining == 0 && !m_starting)
            complete();
    }

    // (par exec SYNC BRANCH...), a finished branch as (seq nothing); the graph and γ
    // beside it.
    lang::Node residual(CheckpointOut &out) const override {
        lang::Node par;
        par.kind = lang::NodeKind::Par;
        par.pos = m_node.pos;
        par.id = id();
        par.state = lang::State::Exec;
        par.name = m_node.name;
        for (std::size_t b = 0; b < m_branches.size(); ++b) {
            if (m_branches[b] && !m_branches[b]->finished()) {
                par.children.push_back(m_branches[b]->residual(out));
                continue;
            }
            lang::Node nothing;
            nothing.kind = lang::NodeKind::Nothing;
            nothing.id = kNoNode;
            lang::Node done = lang::Node::seq({nothing});
            done.id = m_frame.idPrefix + m_node.children[b].id;
            par.children.push_back(std::move(done));
        }
        out.graph(graphExpr());
        return par;
    }

    void restore(CheckpointIn &in) override {
        const CheckpointIn::Graph *graph = in.graph(id());
        if (!graph)
            return in.fail(std::to_string(m_node.pos.line) + ":" + std::to_string(m_node.pos.column)
                           + ": no (graph \"" + id() + "\" ...) for this running par");
        ++m_state.graphNumber;
        m_state.runtime = GraphRuntime(
            lang::SyncGraph::fromParts(graph->vertices, graph->edges, graph->withPairs));
        for (const std::string &path : graph->gamma)
            m_machine.launched(&m_state, path);
        Frame inner = m_frame;
        inner.graphPar = &m_state;
        inner.gammaPar = &m_state;
        for (std::size_t b = 0; b < m_node.children.size(); ++b) {
            const lang::Node &branch = m_node.children[b];
            bool done =
                branch.children.size() == 1 && branch.children[0].kind == lang::NodeKind::Nothing;
            m_branches.push_back(done ? nullptr
                                      : residualRunner(m_machine, branch, inner, this,
                                                       childKey(static_cast<std::uint32_t>(b))));
            m_remaining += done ? 0 : 1;
        }
        m_starting = true;
        for (auto &branch : m_branches)
            if (branch)
                branch->restore(in);
        m_starting = false;
        // The delayed wake in the order they were delayed, as in the uninterrupted run.
        auto rank = [&](ActRunner *runner) {
            auto it = std::find(graph->delayed.begin(), graph->delayed.end(), runner->localName());
            return it - graph->delayed.begin();
        };
        std::stable_sort(m_state.delayed.begin(), m_state.delayed.end(),
                         [&](ActRunner *a, ActRunner *b) { return rank(a) < rank(b); });
        if (in.recovery) {
            std::vector<int> groups;
            for (const auto &[v, runner] : m_state.armed)
                groups.push_back(m_state.runtime.group(v));
            for (int group : groups)
                m_machine.startArmedIfComplete(m_state, group);
        }
        if (m_remaining == 0)
            complete();
    }

private:
    // (graph ID (vertices ...) (edges (A B) ...) (with (A B) ...) (delayed ...) (gamma ...)):
    // only what is still in the graph; a vertex that left constrains nothing any more.
    lang::SExpr graphExpr() const {
        const GraphRuntime &runtime = m_state.runtime;
        const lang::SyncGraph &g = runtime.graph();
        std::vector<lang::SExpr> vertices;
        for (std::size_t v = 0; v < g.size(); ++v)
            if (runtime.inGraph(static_cast<int>(v)))
                vertices.push_back(symbolExpr(g.name(static_cast<int>(v))));
        auto pairs = [&](const char *head, auto &&each) {
            std::vector<lang::SExpr> items;
            each([&](int a, int b) {
                if (runtime.inGraph(a) && runtime.inGraph(b))
                    items.push_back(listExpr({symbolExpr(g.name(a)), symbolExpr(g.name(b))}));
            });
            return formExpr(head, std::move(items));
        };
        lang::SExpr edges = pairs("edges", [&](auto add) {
            for (auto [a, b] : g.edges())
                add(a, b);
        });
        // The groups as they stand: a group is fixed when the par starts (semantics.md §4),
        // so members still in the graph stay one group even when the member that joined
        // them has left. Each is written as a chain of its members in term order.
        lang::SExpr with = pairs("with", [&](auto add) {
            std::unordered_map<int, int> lastOfGroup;
            for (std::size_t v = 0; v < g.size(); ++v) {
                int vertex = static_cast<int>(v);
                if (!runtime.inGraph(vertex))
                    continue;
                auto [last, first] = lastOfGroup.try_emplace(g.group(vertex), vertex);
                if (!first) {
                    add(last->second, vertex);
                    last->second = vertex;
                }
            }
        });
        std::vector<lang::SExpr> delayed;
        for (ActRunner *runner : m_state.delayed)
            if (runner->isDelayed())
                delayed.push_back(symbolExpr(std::string(runner->localName())));
        std::vector<lang::SExpr> gamma;
        for (const std::string &path : m_state.gamma)
            gamma.push_back(stringExpr(path));
        return formExpr("graph",
                        {stringExpr(id()), formExpr("vertices", std::move(vertices)),
                         std::move(edges), std::move(with), formExpr("delayed", std::move(delayed)),
                         formExpr("gamma", std::move(gamma))});
    }

    void complete() {
        m_machine.parEnded(&m_node);
        m_machine.stopAll(m_state.gamma); // Par 6
        m_machine.setStatus(*this, NodeStatus::Done);
        finish();
    }

    ParState m_state;
    std::vector<RunnerPtr> m_branches;
    std::size_t m_remaining = 0;
    bool m_starting = false;
};

} // namespace

RunnerPtr makeRunner(
    Machine &machine, const lang::Node &node, const Frame &frame, Runner *parent, TermKey key) {
    switch (node.kind) {
    case lang::NodeKind::Seq:
        return makeRunnerOf<SeqRunner>(machine, node, frame, parent, std::move(key));
    case lang::NodeKind::Par:
        return makeRunnerOf<ParRunner>(machine, node, frame, parent, std::move(key));
    case lang::NodeKind::Act:
        return makeRunnerOf<ActRunner>(machine, node, frame, parent, std::move(key));
    case lang::NodeKind::Cond:
        return makeRunnerOf<CondRunner>(machine, node, frame, parent, std::move(key));
    case lang::NodeKind::Tq:
        return makeRunnerOf<TqRunner>(machine, node, frame, parent, std::move(key));
    case lang::NodeKind::Alt:
        return makeRunnerOf<AltRunner>(machine, node, frame, parent, std::move(key));
    case lang::NodeKind::React:
        return makeRunnerOf<ReactRunner>(machine, node, frame, parent, std::move(key));
    case lang::NodeKind::Nothing:
        break;
    }
    return makeRunnerOf<NothingRunner>(machine, node, frame, parent, std::move(key));
}

} // namespace yalta::exec::detail
