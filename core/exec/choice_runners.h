#pragma once

#include "exec/machine.h"

namespace yalta::exec::detail {

// A runner that asks the environment a question carrying the scope's parameters
// (Qcond, Qevent), reading the data they need first (semantics.md §3.3).
class AskingRunner : public Runner {
public:
    using Runner::Runner;

    void collectWaiting(std::vector<Runner *> &out) override;
    WaitKind waitKind() const override;
    bool expectsValue(const std::string &path) const override;
    void take(const Signal &input) override;

protected:
    enum class Phase { Next, Reading, Asking, Await, Branch, Done };

    // Starts asking: Qval first if needed, else the question at once.
    void ask();
    virtual Signal question() const = 0;
    virtual WaitKind answerKind() const = 0;
    virtual void answered(const Signal &input) = 0;
    // Sends the question once its parameters are read.
    bool sendQuestion();
    Params scopeParams();

    Phase m_phase = Phase::Next;
    ParamReader m_reader;
    std::unique_ptr<Runner> m_branch;
};

// Cond 1-4: each condition in turn is asked; ok runs its branch, nok drops it and tries
// the next, T runs at once; with none, the cond reduces to nothing.
class CondRunner : public AskingRunner {
public:
    CondRunner(Machine &machine, const lang::Node &node, Frame frame);
    bool sweep() override;
    bool finished() const override { return m_phase == Phase::Done; }
    const std::string &waitName() const override;
    bool accepts(const Signal &input, std::string &reason) const override;
    Waiting describeWait() const override;

private:
    Signal question() const override;
    WaitKind answerKind() const override { return WaitKind::Condition; }
    void answered(const Signal &input) override;
    void choose(std::size_t branch);

    std::size_t m_guard = 0;
};

// Tq 1-3: before each iteration Qcond; ok gives (seq S (tq c S)), nok ends the loop. A
// loop on T starts at most one iteration per reaction.
class TqRunner : public AskingRunner {
public:
    TqRunner(Machine &machine, const lang::Node &node, Frame frame);
    bool sweep() override;
    bool finished() const override { return m_phase == Phase::Done; }
    const std::string &waitName() const override { return m_node.guards.front().condition.text; }
    bool accepts(const Signal &input, std::string &reason) const override;
    Waiting describeWait() const override;

private:
    Signal question() const override;
    WaitKind answerKind() const override { return WaitKind::Condition; }
    void answered(const Signal &input) override;
    void startIteration();

    int m_iterations = 0;
    long long m_lastStart = -1;
};

// Alt 1-2: Qalt(num), then the operator's Ralt(num, i) gives branch i.
class AltRunner : public AskingRunner {
public:
    AltRunner(Machine &machine, const lang::Node &node, Frame frame);
    bool sweep() override;
    bool finished() const override { return m_phase == Phase::Done; }
    const std::string &waitName() const override { return m_path; }
    bool accepts(const Signal &input, std::string &reason) const override;
    Waiting describeWait() const override;

private:
    Signal question() const override;
    WaitKind answerKind() const override { return WaitKind::Alt; }
    void answered(const Signal &input) override;

    std::string m_path;
};

// React 1-2: Qevent(ev, prem ρ), then the first Revent(ev) reduces it.
class ReactRunner : public AskingRunner {
public:
    ReactRunner(Machine &machine, const lang::Node &node, Frame frame);
    bool sweep() override;
    bool finished() const override { return m_phase == Phase::Done; }
    const std::string &waitName() const override { return m_node.name.text; }
    bool accepts(const Signal &input, std::string &reason) const override;
    Waiting describeWait() const override;

private:
    Signal question() const override;
    WaitKind answerKind() const override { return WaitKind::Event; }
    void answered(const Signal &input) override;
};

} // namespace yalta::exec::detail
