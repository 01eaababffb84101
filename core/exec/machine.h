#pragma once

// The interpreter's inside: the run-time counterpart of each plan-term node (a Runner),
// the state of each running par, and the Machine that owns them and collects what a
// reaction emits. Used by interpreter.cpp and the runner files only.

#include "exec/action_table.h"
#include "exec/block_pool.h"
#include "exec/checkpoint_in.h"
#include "exec/checkpoint_out.h"
#include "exec/graph_runtime.h"
#include "exec/interpreter.h"
#include "exec/interpreter_observers.h"
#include "exec/status_table.h"
#include "exec/term_key.h"
#include "expr/evaluator.h"
#include "lang/program.h"

#include <array>
#include <cstdint>
#include <map>
#include <memory>
#include <memory_resource>
#include <string>
#include <unordered_map>
#include <vector>

namespace yalta::exec::detail {

class Machine;
class Runner;
class ActRunner;

// A running par: its synchronisation graph, the actions it holds delayed, the `with`
// members armed and waiting for their partners, and γ, the continuous actions launched in
// its branches.
struct ParState {
    explicit ParState(lang::SyncGraph graph)
        : runtime(std::move(graph)) {}

    GraphRuntime runtime;
    int graphNumber = 0; // counts the graphs runtime held (an online edit makes a new one)
    std::vector<ActRunner *> delayed;
    std::map<int, ActRunner *> armed;     // by vertex, so term order
    std::unordered_map<int, int> armedIn; // by group: how many members are armed
    std::vector<std::string> gamma;
};

// Where a runner stands: its parameters (prem ρ), the par whose graph its actions belong
// to (prem G; none at the top of a composite body), the par whose γ collects its
// continuous actions, and how its names and ids are prefixed inside composite bodies.
struct Frame {
    const expr::EvalScope *scope = nullptr;
    ParState *graphPar = nullptr;
    ParState *gammaPar = nullptr;
    std::string pathPrefix; // "" or "cm." for the body of composite instance cm
    std::string idPrefix;   // "" or "0.2:" for the body of the act node 0.2
    const ActionTable *actions = nullptr;
    const lang::ClassDecl *owner = nullptr; // null: the main plan
    // A body restored from a checkpoint: its term names actions and alternatives by their
    // paths already ("cm.go"), and its node ids are already the original ones.
    bool namesArePaths = false;

    // The node's name as its class body declares it ("go").
    std::string_view localName(const lang::Node &node) const {
        std::string_view name = node.name.text;
        if (namesArePaths && name.substr(0, pathPrefix.size()) == pathPrefix)
            name.remove_prefix(pathPrefix.size());
        return name;
    }
    // Its run-time path ("cm.go").
    std::string pathOf(const lang::Node &node) const {
        return namesArePaths ? node.name.text : pathPrefix + node.name.text;
    }
};

// What a waiting runner can consume, for routing the inputs of a reaction.
enum class WaitKind { None, Action, Condition, Event, Alt, Values };
constexpr int kWaitKinds = 6;

// Orders runners by their keys, held by pointer: a runner outlives its entries (it is
// freed only after the reaction, and forgets itself then).
struct ByTermOrder {
    bool operator()(const TermKey *a, const TermKey *b) const { return *a < *b; }
};

// Runners come and go by the thousand in a long plan (a sequence frees each
// instruction's runner once it reduces, a loop makes its body again each iteration), so
// they live in their machine's BlockPool: a run in steady state allocates no runner. A
// runner is made by makeRunnerOf and owned through a RunnerPtr, which gives its block
// back to the pool it came from.
struct RunnerDeleter {
    void operator()(Runner *runner) const;
};
using RunnerPtr = std::unique_ptr<Runner, RunnerDeleter>;

// The run-time counterpart of one plan-term node. Its parent owns it. A runner fires its
// own input-free rule when the agenda reaches it (step), consumes the inputs routed to
// it (take), and tells its parent when it reduces (finish).
class Runner {
public:
    Runner(Machine &machine, const lang::Node &node, Frame frame, Runner *parent, TermKey key);
    virtual ~Runner();
    Runner(const Runner &) = delete;
    Runner &operator=(const Runner &) = delete;

    // Called once, right after construction: starts the node's children, or puts the node
    // on the agenda when it has a rule to fire.
    virtual void begin() = 0;
    // Its input-free rule, when the agenda reaches it.
    virtual void step() {}
    // A child reduced; called from within that child's transition.
    virtual void childFinished(Runner &child) { (void)child; }
    bool finished() const { return m_finished; }

    // What it waits for now (None when it waits for no input).
    virtual WaitKind waitKind() const { return WaitKind::None; }
    // Whether the end-of-run report lists it (waiting for an input, or delayed or armed).
    virtual bool listedAsWaiting() const { return waitKind() != WaitKind::None; }
    // For routing: the name an input must carry to reach this runner.
    virtual const std::string &waitName() const { return m_node.name.text; }
    // The main plan's action whose answers it waits for, if it is one (see Registration).
    virtual const ResolvedAction *planAction() const { return nullptr; }
    // For Qval routing: the data paths it still expects.
    virtual std::vector<std::string> expectedPaths() const { return {}; }
    // Whether this runner would take the input; if not, why.
    virtual bool accepts(const Signal &input, std::string &reason) const;
    virtual void take(const Signal &input);
    virtual Waiting describeWait() const;
    // Checkpoints (semantics.md §8): the node's residual term, its states written in and
    // what they do not say added to out; and, on resuming, the runner built on that
    // residual term takes its state back from it (instead of begin()). A node that
    // cannot be at a reaction boundary in that state makes in fail.
    virtual lang::Node residual(CheckpointOut &out) const;
    virtual void restore(CheckpointIn &in);
    // The order in which this runner asked its question (first asked, first answered).
    long long askedAt() const { return m_askedAt; }
    // A reduction made while the inputs are delivered reaches the parent in phase 2
    // (semantics.md §3), when the agenda comes to this runner.
    bool reductionPending() const { return m_reductionPending; }
    void reduce();

    const std::string &id() const { return m_id; }
    const lang::Node &node() const { return m_node; }
    const Frame &frame() const { return m_frame; }
    const TermKey &key() const { return m_key; }
    // Its node's place in the main plan's term (StatusTable), or StatusTable::kNoPlace.
    int place() const { return m_place; }

    // The machine's record of how this runner is registered as waiting.
    struct Registration {
        bool listed = false;
        WaitKind kind = WaitKind::None;
        std::string_view name; // views the runner's own name, stable while it lives
        std::vector<std::string> paths;
        // The links of a list through the runners' registrations.
        struct Links {
            Runner *previous = nullptr;
            Runner *next = nullptr;
        };
        // An answer awaited by an action of the main plan: the runners awaiting one for
        // that action are a list, its head by the action's index in the plan's table (no
        // name hashed to join or leave it).
        int planAction = -1;
        Links awaiting;
        // The runners listed as waiting (waiting()) are a list too, in no order: the
        // query sorts them, joining and leaving it costs nothing.
        Links inWaitingList;
    };
    Registration &registration() { return m_registration; }
    // The block it lives in (makeRunnerOf): its pool and size.
    struct Block {
        BlockPool *pool = nullptr;
        std::size_t size = 0;
    };
    Block &block() { return m_block; }
    // Where the inputs routed to it in this reaction are (Machine::route), or -1.
    int &routedSlot() { return m_routedSlot; }
    int routedSlot() const { return m_routedSlot; }
    // Whether it is in one of the agenda's rounds (so that forgetting it looks there).
    bool &onAgenda() { return m_onAgenda; }

protected:
    // Reduces: the parent is told (or the machine, for the root).
    void finish();
    void schedule();
    // To call after every change of what it waits for.
    void waitChanged();
    TermKey childKey(std::uint32_t slot) const;
    // The place of one of its node's children (kNoPlace for a node of another term).
    int placeOfChild(const lang::Node &child);

    Machine &m_machine;
    const lang::Node &m_node;
    Frame m_frame;
    Runner *m_parent;
    std::string m_id; // the stable id, prefixed inside composite bodies
    TermKey m_key;
    int m_place = StatusTable::kNoPlace;
    StatusTable::ChildHint m_childHint;
    long long m_askedAt = 0;
    bool m_finished = false;
    bool m_reductionPending = false;
    Registration m_registration;
    int m_routedSlot = -1;
    bool m_onAgenda = false;
    Block m_block;
};

// Reads the values a signal's parameters need (Qval, then Rval), then evaluates them.
class ParamReader {
public:
    // Sets up the reading of these paths; true if there are any to ask for.
    bool start(std::vector<std::string> paths);
    // Emits Qval for each path, once, in order; returns the order of the asking.
    long long ask(Machine &machine) const;
    const std::vector<std::string> &paths() const { return m_paths; }
    bool expects(const std::string &path) const;
    void receive(const std::string &path, const expr::Value &value);
    bool complete() const { return m_values.size() == m_paths.size(); }
    const expr::DataValues &values() const { return m_values; }
    void reset();
    // (read (paths P ...) (values (P V) ...)) for a checkpoint, and back.
    lang::SExpr toExpr() const;
    void restore(const lang::SExpr *read, CheckpointIn &in);

private:
    std::vector<std::string> m_paths;
    expr::DataValues m_values;
};

// A runner of type T in a block of its machine's pool.
template<typename T, typename... Args>
std::unique_ptr<T, RunnerDeleter> makeRunnerOf(Machine &machine, Args &&...args);

RunnerPtr makeRunner(
    Machine &machine, const lang::Node &node, const Frame &frame, Runner *parent, TermKey key);
// On resuming: the runner for a node of a checkpoint's residual term, to restore (as
// makeRunner's is to begin). The forms (seq BODY (act ActComp a final)) and
// (seq BODY (tq c S)), whose seq stands for no plan node, give the composite action a
// running BODY and the loop running an iteration BODY.
RunnerPtr residualRunner(
    Machine &machine, const lang::Node &node, const Frame &frame, Runner *parent, TermKey key);
// The residual term of a node that has not started: itself, with its ids and (in a
// composite's body) its names as the checkpoint writes them.
lang::Node pendingTerm(const lang::Node &node, const Frame &frame);
// A node of the residual term that stands for no node of the plan.
inline constexpr const char *kNoNode = "-";

// Owns the run: the program's tables, the root runner, the statuses, and the signals of
// the reaction in progress.
class Machine {
public:
    explicit Machine(std::shared_ptr<lang::Program> program);
    // The runners go first: each forgets itself in the tables declared after them.
    ~Machine();

    // The reaction's signals go into `into`, emptied first (its vectors keep their room).
    void react(const std::vector<Signal> &inputs, Reaction &into);

    // During a reaction.
    void emit(Signal signal);
    void emitInternal(Signal signal);
    void setStatus(const std::string &id, NodeStatus status);
    void setStatus(const Runner &runner, NodeStatus status);
    // A main-plan node's place, from its parent runner's (StatusTable::childPlace).
    int childPlace(int parentPlace, std::size_t index, StatusTable::ChildHint &hint) const {
        return m_status.childPlace(parentPlace, index, hint);
    }
    // Resuming (checkpoint_machine.cpp): restores the run from the program's checkpoint.
    Status restore(bool recovery);
    // The program as a checkpoint of this run, `extra` (the run's own items) added.
    lang::Program checkpoint(std::vector<lang::SExpr> extra) const;
    bool resumed() const { return m_resumed; }
    void setIterations(const std::string &id, int count);
    // Every node of subtree, ids prefixed, marked skipped; its vertices leave graph.
    // `place`: the subtree's place in the main plan's term, or StatusTable::kNoPlace.
    void skip(const lang::Node &subtree, const Frame &frame, int place);
    // supp(G, v) for an action: leaves the graph and wakes the delayed (Ract again).
    void leaveGraph(ParState *par, std::string_view action);
    void leaveGraphAt(ParState *par, int vertex);
    // The group's armed members start if every member still in the graph is armed.
    void startArmedIfComplete(ParState &par, int group);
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
    // A runner that will fire in the next reaction without input (a tq T loop).
    void defer(Runner *runner) { m_deferred.push_back(runner); }
    // The agenda (semantics.md §3): a runner ahead of the cursor fires in this round, one
    // behind it (or at it) in the next.
    void enqueue(Runner *runner);
    // Phase 1 of a reaction: the inputs are being delivered; only the consuming rules
    // fire, what follows from them waits for phase 2.
    bool delivering() const { return m_delivering; }
    void deferReduction(Runner *runner);
    // Waiting registry: where inputs are routed, and what the run reports as waiting.
    void updateWaiting(Runner *runner);
    void forget(Runner *runner);
    // A finished child, freed once the reaction is over (it may still be on the stack).
    void bury(RunnerPtr runner) { m_graveyard.push_back(std::move(runner)); }
    void rootFinished() { m_rootFinished = true; }

    // Online modification (plan_edit.cpp).
    EditVerdict verifyEdit(const PlanEdit &edit) const;
    EditVerdict applyEdit(const PlanEdit &edit);
    // The running pars, by their plan node, so that an edit recomputes their graphs.
    void parStarted(const lang::Node *par, ParState *state, const lang::ClassDecl *owner) {
        m_runningPars[par] = {state, owner};
    }
    void parEnded(const lang::Node *par) { m_runningPars.erase(par); }

    bool completed() const { return m_completed; }
    bool canMoveWithoutInput() const { return !m_deferred.empty() && !m_completed; }
    std::vector<Waiting> waiting() const;
    NodeStatus status(const std::string &id) const;
    int iterations(const std::string &id) const;
    Subscription observe(InterpreterObserver &observer) { return m_observers.subscribe(observer); }
    // Evaluation scopes live as long as the run: a composite's body keeps a pointer to
    // its own.
    expr::EvalScope *newScope();
    // Where its runners live (see RunnerPtr).
    BlockPool &runnerBlocks() { return m_pool.blocks(); }

private:
    void start();
    void route(const std::vector<Signal> &inputs);
    const std::vector<const Signal *> &routed(const Runner *runner) const;
    void routeTo(Runner *runner, const Signal &input);
    void runAgenda();
    using RunnerList = std::pmr::vector<Runner *>;
    const RunnerList &waitingFor(WaitKind kind, const std::string &name) const;
    // The first runner in term order awaiting an answer for this action, or null.
    Runner *firstAwaiting(const std::string &action) const;
    int planActionIndex(const Runner &runner) const;
    void ignore(const Signal &signal, std::string reason);
    void unregisterWaiting(Runner *runner);
    void wakeDelayed(ParState &par);

    // Where the agenda, the waiting registry and the routing take their nodes from: freed
    // nodes are reused, so a run in steady state does not allocate for them. Declared
    // first, it goes last.
    BlockPoolResource m_pool;
    std::shared_ptr<lang::Program> m_shared; // online edits change it (semantics.md §9)
    lang::Program &m_program;
    ActionTable m_planActions;
    std::unordered_map<const lang::ClassDecl *, ActionTable> m_classActions;
    std::vector<std::unique_ptr<expr::EvalScope>> m_scopes;
    expr::EvalScope *m_planScope;
    RunnerPtr m_root;
    StatusTable m_status;
    std::unordered_map<std::string, int> m_iterations;
    std::vector<std::string> m_planGamma;           // continuous actions launched outside any par
    std::unordered_map<std::string, int> m_running; // launched continuous actions, by path
    InterpreterObservers m_observers;
    Reaction *m_current = nullptr;
    long long m_askOrder = 0;
    long long m_reactionNumber = 0;
    bool m_completed = false;
    bool m_rootFinished = false;
    bool m_resumed = false;
    // What restoring emitted (recovery: the queries asked again): the first reaction's.
    Reaction m_restored;

    using TermOrdered = std::pmr::map<const TermKey *, Runner *, ByTermOrder>;
    TermOrdered m_round{&m_pool};
    TermOrdered m_nextRound{&m_pool};
    const TermKey *m_cursor = nullptr;
    bool m_inRound = false;
    bool m_delivering = false;
    std::vector<Runner *> m_deferred;
    std::vector<RunnerPtr> m_graveyard;

    struct RunningPar {
        ParState *state;
        const lang::ClassDecl *owner;
    };
    std::unordered_map<const lang::Node *, RunningPar> m_runningPars;

    Runner *m_firstListed = nullptr; // through Registration::inWaitingList
    using ByName = std::pmr::unordered_map<std::string_view, RunnerList>;
    std::array<ByName, kWaitKinds> m_byName{ByName(&m_pool), ByName(&m_pool), ByName(&m_pool),
                                            ByName(&m_pool), ByName(&m_pool), ByName(&m_pool)};
    std::pmr::unordered_map<std::string, RunnerList> m_byPath{&m_pool};
    std::vector<Runner *> m_awaitingPlanAction; // by the action's index in m_planActions
    // A reaction's inputs, routed: the runners they go to, in the order first reached, and
    // for each (at its routedSlot) the inputs it takes. Kept from one reaction to the next
    // for their room.
    std::vector<Runner *> m_receivers;
    std::vector<std::vector<const Signal *>> m_routed;
};

template<typename T, typename... Args>
std::unique_ptr<T, RunnerDeleter> makeRunnerOf(Machine &machine, Args &&...args) {
    BlockPool &pool = machine.runnerBlocks();
    void *block = pool.take(sizeof(T));
    T *runner = nullptr;
    try {
        runner = new (block) T(machine, std::forward<Args>(args)...);
    } catch (...) {
        pool.give(block, sizeof(T));
        throw;
    }
    runner->block() = {&pool, sizeof(T)};
    return std::unique_ptr<T, RunnerDeleter>(runner);
}

inline void RunnerDeleter::operator()(Runner *runner) const {
    Runner::Block block = runner->block();
    runner->~Runner();
    block.pool->give(runner, block.size);
}

} // namespace yalta::exec::detail
