#pragma once

#include "exec/machine.h"

namespace yalta::exec::detail {

// A runner that asks the environment a question carrying the scope's parameters
// (Qcond, Qevent), reading the data they need first (semantics.md §3.3).
class AskingRunner : public Runner {
public:
    using Runner::Runner;

    void begin() override { schedule(); }
    void step() override;
    void childFinished(Runner &branch) override;
    bool accepts(const Signal &input, std::string &reason) const override;
    WaitKind waitKind() const override;
    std::vector<std::string> expectedPaths() const override;
    void take(const Signal &input) override;
    lang::Node residual(CheckpointOut &out) const override;
    void restore(CheckpointIn &in) override;

protected:
    enum class Phase { Next, Reading, Await, Branch, Done };

    // Starts asking: Qval first if needed, else the question at once.
    void ask();
    // The question it asks: Qcond(c), Qalt(num) or Qevent(ev), about what it waits for.
    Signal question() const;
    virtual SignalKind questionKind() const = 0;
    virtual WaitKind answerKind() const = 0;
    virtual void answered(const Signal &input) = 0;
    // Phase Next: the node's first rule (ask, or choose at once).
    virtual void next() = 0;
    virtual bool acceptsAnswer(const Signal &input, std::string &reason) const = 0;
    static bool isConditionAnswer(const Signal &input, std::string &reason);
    // Sends the question once its parameters are read.
    void sendQuestion();
    expr::Params scopeParams();
    // The end line's state (cli.md §3): "values" while it reads, else "await".
    const char *waitState() const { return m_phase == Phase::Reading ? "values" : "await"; }
    void setPhase(Phase phase);
    // The branch chosen: the node runs it (its status back to running).
    void runBranch(const lang::Node &branch, std::uint32_t slot);
    // What follows the end of the branch: the node reduces, or (tq) asks again.
    virtual void branchDone();
    // Checkpoints: the node asking (its state await written in), and the node whose
    // branch runs (the branch in its place: the cond or alt reduced to it).
    virtual lang::Node askingTerm() const = 0;
    virtual lang::Node runningTerm(CheckpointOut &out) const;
    // Restoring a node whose term says it awaits its answer; and one whose term says
    // nothing of its state.
    void restoreAwaiting(CheckpointIn &in);
    virtual void restoreIdle(CheckpointIn &in) {
        (void)in;
        begin();
    }
    virtual bool awaitsInTerm() const = 0;

    Phase m_phase = Phase::Next;
    ParamReader m_reader;
    RunnerPtr m_branch;
};

// Cond 1-4: each condition in turn is asked; ok runs its branch, nok drops it and tries
// the next, T runs at once; with none, the cond reduces to nothing.
class CondRunner : public AskingRunner {
public:
    CondRunner(Machine &machine, const lang::Node &node, Frame frame, Runner *parent, TermKey key);
    const std::string &waitName() const override;
    Waiting describeWait() const override;

private:
    SignalKind questionKind() const override { return SignalKind::Qcond; }
    void next() override;
    bool acceptsAnswer(const Signal &input, std::string &reason) const override;
    WaitKind answerKind() const override { return WaitKind::Condition; }
    void answered(const Signal &input) override;
    void choose(std::size_t branch);
    lang::Node askingTerm() const override;
    bool awaitsInTerm() const override;

    std::size_t m_guard = 0;
};

// Tq 1-3: before each iteration Qcond; ok gives (seq S (tq c S)), nok ends the loop. A
// loop on T starts at most one iteration per reaction.
class TqRunner : public AskingRunner {
public:
    TqRunner(Machine &machine, const lang::Node &node, Frame frame, Runner *parent, TermKey key);
    const std::string &waitName() const override { return m_node.guards.front().condition.text; }
    Waiting describeWait() const override;
    // Before restore(): an iteration runs, as that residual term.
    void restoreRunningIteration(const lang::Node &body) { m_runningIteration = &body; }

private:
    SignalKind questionKind() const override { return SignalKind::Qcond; }
    void next() override;
    bool acceptsAnswer(const Signal &input, std::string &reason) const override;
    WaitKind answerKind() const override { return WaitKind::Condition; }
    void answered(const Signal &input) override;
    void branchDone() override;
    void startIteration();
    void restore(CheckpointIn &in) override;
    lang::Node residual(CheckpointOut &out) const override;
    lang::Node askingTerm() const override;
    lang::Node runningTerm(CheckpointOut &out) const override;
    bool awaitsInTerm() const override;
    void restoreIdle(CheckpointIn &in) override;
    // Iteration i's body, then the loop asking again: term order (seq S (tq c S)).
    std::uint32_t bodySlot() const { return static_cast<std::uint32_t>(2 * (m_iterations - 1)); }

    int m_iterations = 0;
    long long m_lastStart = -1;
    TermKey m_base; // the loop's own place; its iterations and re-asks follow it
    const lang::Node *m_runningIteration = nullptr;
};

// Alt 1-2: Qalt(num), then the operator's Ralt(num, i) gives branch i.
class AltRunner : public AskingRunner {
public:
    AltRunner(Machine &machine, const lang::Node &node, Frame frame, Runner *parent, TermKey key);
    // The waiting registry views m_path: it must forget this runner before m_path dies.
    ~AltRunner() override { m_machine.forget(this); }
    const std::string &waitName() const override { return m_path; }
    Waiting describeWait() const override;

private:
    SignalKind questionKind() const override { return SignalKind::Qalt; }
    void next() override;
    bool acceptsAnswer(const Signal &input, std::string &reason) const override;
    WaitKind answerKind() const override { return WaitKind::Alt; }
    void answered(const Signal &input) override;
    lang::Node askingTerm() const override;
    bool awaitsInTerm() const override;

    std::string m_path;
};

// React 1-2: Qevent(ev, prem ρ), then the first Revent(ev) reduces it.
class ReactRunner : public AskingRunner {
public:
    ReactRunner(Machine &machine, const lang::Node &node, Frame frame, Runner *parent, TermKey key);
    const std::string &waitName() const override { return m_node.name.text; }
    Waiting describeWait() const override;

private:
    SignalKind questionKind() const override { return SignalKind::Qevent; }
    void next() override;
    bool acceptsAnswer(const Signal &input, std::string &reason) const override;
    WaitKind answerKind() const override { return WaitKind::Event; }
    void answered(const Signal &input) override;
    lang::Node askingTerm() const override;
    bool awaitsInTerm() const override;
};

} // namespace yalta::exec::detail
