// Runners for the structural rules: nothing, Seq 1-2, Par 1-6 (and makeRunner).

#include "exec/act_runner.h"
#include "exec/choice_runners.h"

namespace yalta::exec::detail {

namespace {

// `nothing` reduces at once.
class NothingRunner : public Runner {
public:
    using Runner::Runner;
    bool sweep() override {
        if (m_done)
            return false;
        m_done = true;
        m_machine.setStatus(id(), NodeStatus::Done);
        return true;
    }
    bool finished() const override { return m_done; }

private:
    bool m_done = false;
};

// Seq 1/2: the head runs; when it reduces, the rest follows.
class SeqRunner : public Runner {
public:
    SeqRunner(Machine &machine, const lang::Node &node, Frame frame)
        : Runner(machine, node, std::move(frame)) {
        m_machine.setStatus(id(), NodeStatus::Running);
    }

    bool sweep() override {
        bool changed = false;
        while (m_next <= m_node.children.size()) {
            if (!m_current) {
                if (m_next == m_node.children.size()) {
                    m_next = m_node.children.size() + 1;
                    m_machine.setStatus(id(), NodeStatus::Done);
                    return true;
                }
                m_current = makeRunner(m_machine, m_node.children[m_next++], m_frame);
                changed = true;
            }
            changed = m_current->sweep() || changed;
            if (!m_current->finished())
                return changed;
            m_current.reset();
        }
        return changed;
    }
    bool finished() const override { return m_next > m_node.children.size(); }
    void collectWaiting(std::vector<Runner *> &out) override {
        if (m_current)
            m_current->collectWaiting(out);
    }

private:
    std::size_t m_next = 0;
    std::unique_ptr<Runner> m_current;
};

// Par 1-6: begin -> exec pushes the par's graph and an empty γ; the branches run side by
// side; when the last one finishes, every continuous action of γ is stopped.
class ParRunner : public Runner {
public:
    ParRunner(Machine &machine, const lang::Node &node, Frame frame)
        : Runner(machine, node, std::move(frame))
        , m_state(lang::SyncGraph::build(node, machine.syncFor(node, m_frame.owner))) {
        m_machine.setStatus(id(), NodeStatus::Running);
        Frame inner = m_frame;
        inner.graphPar = &m_state;
        inner.gammaPar = &m_state;
        for (const lang::Node &branch : m_node.children)
            m_branches.push_back(makeRunner(m_machine, branch, inner));
    }

    bool sweep() override {
        if (m_done)
            return false;
        bool changed = false;
        bool all = true;
        for (auto &branch : m_branches) {
            if (!branch->finished())
                changed = branch->sweep() || changed;
            all = all && branch->finished();
        }
        if (all) {
            m_machine.stopAll(m_state.gamma); // Par 6
            m_done = true;
            m_machine.setStatus(id(), NodeStatus::Done);
            return true;
        }
        return changed;
    }
    bool finished() const override { return m_done; }
    void collectWaiting(std::vector<Runner *> &out) override {
        for (auto &branch : m_branches)
            if (!branch->finished())
                branch->collectWaiting(out);
    }

private:
    ParState m_state;
    std::vector<std::unique_ptr<Runner>> m_branches;
    bool m_done = false;
};

} // namespace

std::unique_ptr<Runner> makeRunner(Machine &machine, const lang::Node &node, const Frame &frame) {
    switch (node.kind) {
    case lang::NodeKind::Seq:
        return std::make_unique<SeqRunner>(machine, node, frame);
    case lang::NodeKind::Par:
        return std::make_unique<ParRunner>(machine, node, frame);
    case lang::NodeKind::Act:
        return std::make_unique<ActRunner>(machine, node, frame);
    case lang::NodeKind::Cond:
        return std::make_unique<CondRunner>(machine, node, frame);
    case lang::NodeKind::Tq:
        return std::make_unique<TqRunner>(machine, node, frame);
    case lang::NodeKind::Alt:
        return std::make_unique<AltRunner>(machine, node, frame);
    case lang::NodeKind::React:
        return std::make_unique<ReactRunner>(machine, node, frame);
    case lang::NodeKind::Nothing:
        break;
    }
    return std::make_unique<NothingRunner>(machine, node, frame);
}

} // namespace yalta::exec::detail
