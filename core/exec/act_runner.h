#pragma once

#include "exec/machine.h"

namespace yalta::exec::detail {

// An action instance through the rules ActAtom 1-11, ActCont 1-7 and ActComp 1-8:
// readiness in its par's graph, the precondition query, the start (together with its
// `with` partners), the end, traps and the operator's answers, and for a composite its
// expanded body with its own parameter scope.
class ActRunner : public Runner {
public:
    ActRunner(Machine &machine, const lang::Node &node, Frame frame, Runner *parent, TermKey key);
    // The waiting registry views m_path: it must forget this runner before m_path dies.
    ~ActRunner() override { m_machine.forget(this); }

    void begin() override { schedule(); }
    void step() override;
    void childFinished(Runner &body) override;
    WaitKind waitKind() const override;
    bool listedAsWaiting() const override;
    std::vector<std::string> expectedPaths() const override;
    const std::string &waitName() const override { return m_path; }
    const ResolvedAction *planAction() const override;
    bool accepts(const Signal &input, std::string &reason) const override;
    void take(const Signal &input) override;
    Waiting describeWait() const override;
    lang::Node residual(CheckpointOut &out) const override;
    void restore(CheckpointIn &in) override;
    // Before restore(): the action is a composite whose body runs, as that residual term.
    void restoreRunningBody(const lang::Node &body) { m_runningBody = &body; }
    // Its name in its par's graph.
    std::string_view localName() const { return m_frame.localName(m_node); }

    // Called by the machine when the last member of the group passed.
    void startNow();
    bool isDelayed() const { return m_state == State::Delay; }
    void wake(); // Ract(a, again): delay -> nil
    // After an online edit changed its graph: back to nil, to check readiness again.
    void recheck();

private:
    enum class State { Nil, Reading, Delay, Await, Armed, Exec, Body, Final, Trap, Done };
    enum class Trapped { ByPrecondition, ByStop };
    // The signal a Reading action reads its data for (semantics.md §10: afresh for each):
    // pre, start (with a continuous action's effet), effet, back, or the effet of a
    // continuous action terminated.
    enum class Purpose { Pre, Start, Effet, Back, Launch };

    bool ready() const;
    int vertex() const;
    void passed(); // the preconditions hold: start now, or wait armed for the partners
    void trap(Trapped cause, const std::string &word, const std::optional<std::string> &reason);
    void finishAction();
    void launch();
    void setState(State state);
    expr::Params evaluatedParams(std::string &error) const;
    // Asks the data references of the parameters (Qval) before the signal of `purpose`;
    // false when there are none, and the signal can go at once.
    bool readFirst(Purpose purpose);
    // The signal of `purpose`, its parameters evaluated now; an evaluation error traps.
    void proceed(Purpose purpose);
    void alarm(const std::string &word, const std::optional<std::string> &reason);
    Frame bodyFrame();
    void restoreBody(CheckpointIn &in);
    void restoreExtras(CheckpointIn &in);
    void restoreTrapCause(CheckpointIn &in);
    // A checkpoint's (reading PURPOSE): the action was reading its data for that signal.
    bool restoreReading(CheckpointIn &in);

    std::string m_path; // instance path
    const ResolvedAction *m_resolved = nullptr;
    const lang::ActionDecl *m_decl = nullptr;
    const lang::ClassDecl *m_class = nullptr;
    State m_state = State::Nil;
    Trapped m_trapped = Trapped::ByPrecondition;
    std::optional<std::string> m_trapReason; // the alarm's, asked again on recovery
    ParamReader m_reader;
    Purpose m_readingFor = Purpose::Pre;
    expr::Params m_params;
    expr::EvalScope *m_bodyScope = nullptr;
    RunnerPtr m_body;
    const lang::Node *m_runningBody = nullptr; // restoring: the body's residual term
    mutable int m_vertex = -1; // in its par's graph, as of graph number m_vertexGraph
    mutable int m_vertexGraph = -1;
};

} // namespace yalta::exec::detail
