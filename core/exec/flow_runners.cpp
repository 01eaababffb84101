// Runners for the structural rules: nothing, Seq 1-2, Par 1-6 (and makeRunner).

#include "exec/act_runner.h"
#include "exec/choice_runners.h"

namespace yalta::exec::detail {

namespace {

// `nothing` reduces at once.
class NothingRunner : public Runner {
public:
    using Runner::Runner;
    void begin() override {
        m_machine.setStatus(id(), NodeStatus::Done);
        finish();
    }
};

// Seq 1/2: the head runs; when it reduces, the rest follows. A finished instruction's
// runner is freed, so that a long sequence costs only its current instruction.
class SeqRunner : public Runner {
public:
    using Runner::Runner;

    void begin() override {
        m_machine.setStatus(id(), NodeStatus::Running);
        advance();
    }
    void childFinished(Runner &) override {
        m_machine.bury(std::move(m_current));
        if (!m_starting)
            advance();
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
        m_machine.setStatus(id(), NodeStatus::Done);
        finish();
    }

    std::size_t m_next = 0;
    std::unique_ptr<Runner> m_current;
    bool m_starting = false;
};

// Par 1-6: begin -> exec pushes the par's graph and an empty γ; the branches run side by
// side; when the last one finishes, every continuous action of γ is stopped.
class ParRunner : public Runner {
public:
    ParRunner(Machine &machine, const lang::Node &node, Frame frame, Runner *parent, TermKey key)
        : Runner(machine, node, std::move(frame), parent, std::move(key))
        , m_state(lang::SyncGraph::build(node, machine.syncFor(node, m_frame.owner))) {}

    ~ParRunner() override { m_machine.parEnded(&m_node); }

    void begin() override {
        m_machine.setStatus(id(), NodeStatus::Running);
        if (m_frame.idPrefix.empty()) // the main plan's pars: those an edit can reach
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

private:
    void complete() {
        m_machine.parEnded(&m_node);
        m_machine.stopAll(m_state.gamma); // Par 6
        m_machine.setStatus(id(), NodeStatus::Done);
        finish();
    }

    ParState m_state;
    std::vector<std::unique_ptr<Runner>> m_branches;
    std::size_t m_remaining = 0;
    bool m_starting = false;
};

} // namespace

std::unique_ptr<Runner> makeRunner(
    Machine &machine, const lang::Node &node, const Frame &frame, Runner *parent, TermKey key) {
    switch (node.kind) {
    case lang::NodeKind::Seq:
        return std::make_unique<SeqRunner>(machine, node, frame, parent, std::move(key));
    case lang::NodeKind::Par:
        return std::make_unique<ParRunner>(machine, node, frame, parent, std::move(key));
    case lang::NodeKind::Act:
        return std::make_unique<ActRunner>(machine, node, frame, parent, std::move(key));
    case lang::NodeKind::Cond:
        return std::make_unique<CondRunner>(machine, node, frame, parent, std::move(key));
    case lang::NodeKind::Tq:
        return std::make_unique<TqRunner>(machine, node, frame, parent, std::move(key));
    case lang::NodeKind::Alt:
        return std::make_unique<AltRunner>(machine, node, frame, parent, std::move(key));
    case lang::NodeKind::React:
        return std::make_unique<ReactRunner>(machine, node, frame, parent, std::move(key));
    case lang::NodeKind::Nothing:
        break;
    }
    return std::make_unique<NothingRunner>(machine, node, frame, parent, std::move(key));
}

} // namespace yalta::exec::detail
