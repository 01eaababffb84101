#pragma once

// The interpreter's inside: the run-time counterpart of each plan-term node (a Runner),
// the state of each running par, and the Machine that owns them and collects what a
// reaction emits. Used by interpreter.cpp and the runner files only.

#include "exec/evaluator.h"
#include "exec/graph_runtime.h"
#include "exec/interpreter.h"
#include "lang/program.h"

#include <map>
#include <memory>
#include <string>
#include <unordered_map>
#include <vector>

namespace yalta::exec::detail {

class Machine;
class ActRunner;

using ActionTable = std::unordered_map<std::string, const lang::ActionDecl *>;

// A running par: its synchronisation graph, the actions it holds delayed, the `with`
// members armed and waiting for their partners, and γ, the continuous actions launched in
// its branches.
struct ParState {
    explicit ParState(lang::SyncGraph graph)
        : runtime(std::move(graph)) {}

    GraphRuntime runtime;
    std::vector<ActRunner *> delayed;
    std::map<int, ActRunner *> armed;     // by vertex, so term order
    std::unordered_map<int, int> armedIn; // by group: how many members are armed
    std::vector<std::string> gamma;
};

// Where a runner stands: its parameters (prem ρ), the par whose graph its actions belong
// to (prem G; none at the top of a composite body), the par whose γ collects its
// continuous actions, and how its names and ids are prefixed inside composite bodies.
struct Frame {
    const EvalScope *scope = nullptr;
    ParState *graphPar = nullptr;
    ParState *gammaPar = nullptr;
    std::string pathPrefix; // "" or "cm." for the body of composite instance cm
    std::string idPrefix;   // "" or "0.2:" for the body of the act node 0.2
    const ActionTable *actions = nullptr;
    const lang::ClassDecl *owner = nullptr; // null: the main plan
};

// What a waiting runner can consume, for routing the inputs of a reaction.
enum class WaitKind { None, Action, Condition, Event, Alt, Values };

class Runner {
public:
    Runner(Machine &machine, const lang::Node &node, Frame frame);
    virtual ~Runner() = default;

    // Input-free rules; true if anything fired.
    virtual bool sweep() = 0;
    virtual bool finished() const = 0;
    // The runners waiting for an input, in term order (this one, or its active children).
    virtual void collectWaiting(std::vector<Runner *> &out);
    virtual WaitKind waitKind() const { return WaitKind::None; }
    // For routing: the name an input must carry to reach this runner.
    virtual const std::string &waitName() const { return m_node.name.text; }
    // Whether this runner would take the input; if not, why.
    virtual bool accepts(const Signal &input, std::string &reason) const;
    virtual void take(const Signal &input);
    virtual Waiting describeWait() const;
    // The order in which this runner asked its question (first asked, first answered).
    long long askedAt() const { return m_askedAt; }
    // For Qval routing: the data paths still expected.
    virtual bool expectsValue(const std::string &path) const;

    std::string id() const { return m_frame.idPrefix + m_node.id; }
    const lang::Node &node() const { return m_node; }
    const Frame &frame() const { return m_frame; }

protected:
    Machine &m_machine;
    const lang::Node &m_node;
    Frame m_frame;
    long long m_askedAt = 0;
};

// Reads the values a signal's parameters need (Qval, then Rval), then evaluates them.
class ParamReader {
public:
    // Sets up the reading of these paths; true if there are any to ask for.
    bool start(std::vector<std::string> paths);
    const std::vector<std::string> &paths() const { return m_paths; }
    bool expects(const std::string &path) const;
    void receive(const std::string &path, const Value &value);
    bool complete() const { return m_values.size() == m_paths.size(); }
    const DataValues &values() const { return m_values; }
    void reset();

private:
    std::vector<std::string> m_paths;
    DataValues m_values;
};

std::unique_ptr<Runner> makeRunner(Machine &machine, const lang::Node &node, const Frame &frame);

// Owns the run: the program's tables, the root runner, the statuses, and the signals of
// the reaction in progress.
class Machine {
public:
    explicit Machine(const lang::Program &program);

    Reaction react(const std::vector<Signal> &inputs);

    // During a reaction.
    void emit(Signal signal);
    void emitInternal(Signal signal);
    void setStatus(const std::string &id, NodeStatus status);
    void setIterations(const std::string &id, int count);
    // Every node of subtree, ids prefixed, marked skipped; its vertices leave graph.
    void skip(const lang::Node &subtree, const Frame &frame);
    // supp(G, v) for an action: leaves the graph and wakes the delayed (Ract again).
    void leaveGraph(ParState *par, const std::string &action);
    // Every action of subtree still in the graph leaves it (a loop that ended).
    void leaveGraphAll(const lang::Node &subtree, const Frame &frame);
    long long nextAskOrder() { return ++m_askOrder; }
    long long reactionNumber() const { return m_reactionNumber; }
    const lang::Program &program() const { return m_program; }
    const ActionTable *localActions(const lang::ClassDecl *cls) const;
    const lang::SyncDecl *syncFor(const lang::Node &par, const lang::ClassDecl *owner) const;
    // A continuous action launched into gamma (the plan's when gamma is null).
    void launched(ParState *gammaPar, const std::string &action);
    // Stops the continuous actions of gamma (Par 6, or the end of the plan).
    void stopAll(std::vector<std::string> &gamma);
    // A runner asks to run again in the next reaction without input (tq T).
    void wantsAnotherReaction() { m_moveWithoutInput = true; }

    bool completed() const { return m_completed; }
    bool canMoveWithoutInput() const { return m_moveWithoutInput && !m_completed; }
    std::vector<Waiting> waiting() const;
    NodeStatus status(const std::string &id) const;
    int iterations(const std::string &id) const;
    void setObserver(InterpreterObserver *observer) { m_observer = observer; }
    // Evaluation scopes live as long as the run: a composite's body keeps a pointer to
    // its own.
    EvalScope *newScope();

private:
    void start();
    void route(const std::vector<Signal> &inputs,
               std::vector<Runner *> &waiting,
               std::unordered_map<Runner *, std::vector<Signal>> &assigned);
    void ignore(const Signal &signal, std::string reason);
    void wakeDelayed(ParState &par);
    void startArmedIfComplete(ParState &par, int group);

    const lang::Program &m_program;
    ActionTable m_planActions;
    std::unordered_map<const lang::ClassDecl *, ActionTable> m_classActions;
    std::vector<std::unique_ptr<EvalScope>> m_scopes;
    EvalScope *m_planScope;
    std::unique_ptr<Runner> m_root;
    std::unordered_map<std::string, NodeStatus> m_status;
    std::unordered_map<std::string, int> m_iterations;
    std::vector<std::string> m_planGamma;           // continuous actions launched outside any par
    std::unordered_map<std::string, int> m_running; // launched continuous actions, by path
    InterpreterObserver *m_observer = nullptr;
    Reaction *m_current = nullptr;
    long long m_askOrder = 0;
    long long m_reactionNumber = 0;
    bool m_completed = false;
    bool m_moveWithoutInput = false;
};

} // namespace yalta::exec::detail
