#include "exec/interpreter.h"

#include "exec/act_runner.h"
#include "exec/machine.h"

#include <algorithm>

namespace yalta::exec {

namespace detail {

// --- Runner

Runner::Runner(Machine &machine, const lang::Node &node, Frame frame, Runner *parent, TermKey key)
    : m_machine(machine)
    , m_node(node)
    , m_frame(std::move(frame))
    , m_parent(parent)
    , m_id(m_frame.idPrefix + m_node.id)
    , m_key(std::move(key)) {
    if (m_parent)
        m_place = m_parent->placeOfChild(m_node);
    else if (&m_node == &machine.program().plan->body)
        m_place = 0;
}

Runner::~Runner() {
    m_machine.forget(this);
}

void Runner::finish() {
    m_finished = true;
    waitChanged();
    if (m_machine.delivering()) {
        m_reductionPending = true;
        m_machine.deferReduction(this);
        return;
    }
    reduce();
}

void Runner::reduce() {
    m_reductionPending = false;
    if (m_parent)
        m_parent->childFinished(*this);
    else
        m_machine.rootFinished();
}

void Runner::schedule() {
    m_machine.enqueue(this);
}

void Runner::waitChanged() {
    m_machine.updateWaiting(this);
}

int Runner::placeOfChild(const lang::Node &child) {
    const std::vector<lang::Node> &children = m_node.children;
    if (m_place == StatusTable::kNoPlace || children.empty() || &child < children.data()
        || &child >= children.data() + children.size())
        return StatusTable::kNoPlace; // a composite's body, or a checkpoint's form
    auto index = static_cast<std::size_t>(&child - children.data());
    return m_machine.childPlace(m_place, index, m_childHint);
}

TermKey Runner::childKey(std::uint32_t slot) const {
    TermKey key = m_key;
    key.push_back(slot);
    return key;
}

bool Runner::accepts(const Signal &, std::string &reason) const {
    reason = "nothing waits for it";
    return false;
}

void Runner::take(const Signal &) {}

Waiting Runner::describeWait() const {
    return {id(), "", "", ""};
}

// --- ParamReader

bool ParamReader::start(std::vector<std::string> paths) {
    m_paths = std::move(paths);
    m_values.clear();
    return !m_paths.empty();
}

long long ParamReader::ask(Machine &machine) const {
    long long order = machine.nextAskOrder();
    for (const std::string &path : m_paths) {
        Signal q;
        q.kind = SignalKind::Qval;
        q.subject = path;
        machine.emit(std::move(q));
    }
    return order;
}

bool ParamReader::expects(const std::string &path) const {
    return std::find(m_paths.begin(), m_paths.end(), path) != m_paths.end()
           && !m_values.count(path);
}

void ParamReader::receive(const std::string &path, const expr::Value &value) {
    m_values[path] = value;
}

void ParamReader::reset() {
    m_paths.clear();
    m_values.clear();
}

// --- Machine

Machine::Machine(std::shared_ptr<lang::Program> program)
    : m_shared(std::move(program))
    , m_program(*m_shared) {
    ActionTable::ClassIndex classes;
    for (const lang::ClassDecl &c : m_program.classes)
        classes.emplace(c.name.text, &c);
    m_planActions = ActionTable(m_program.actions, classes);
    m_awaitingPlanAction.assign(m_planActions.size(), nullptr);
    for (const lang::ClassDecl &c : m_program.classes)
        m_classActions.emplace(&c, ActionTable(c.actions, classes));
    if (m_program.plan)
        m_status.index(m_program.plan->body);
    m_planScope = newScope();
    if (m_program.plan)
        for (const lang::Binding &param : m_program.plan->params)
            m_planScope->bind(param.name.text, &param.value, newScope());
}

void Machine::start() {
    // Par 1 and Seq 1 start with the first reaction, where an observer sees them.
    Frame root;
    root.scope = m_planScope;
    root.actions = &m_planActions;
    m_root = makeRunner(*this, m_program.plan->body, root, nullptr, TermKey{});
    m_root->begin();
}

void Machine::enqueue(Runner *runner) {
    if (runner->finished())
        return;
    // An agenda worked in term order (semantics.md §3): behind the cursor is next round.
    bool ahead = !m_inRound || *m_cursor < runner->key();
    if ((ahead ? m_round : m_nextRound).emplace(&runner->key(), runner).second)
        runner->onAgenda() = true;
}

void Machine::deferReduction(Runner *runner) {
    if (m_round.emplace(&runner->key(), runner).second)
        runner->onAgenda() = true;
}

namespace {

// Which of a registration's lists (Registration::awaiting or ::inWaitingList).
using ListLinks = Runner::Registration::Links Runner::Registration::*;

void pushFront(Runner *&head, Runner *runner, ListLinks links) {
    (runner->registration().*links).next = head;
    if (head)
        (head->registration().*links).previous = runner;
    head = runner;
}

void unlink(Runner *&head, Runner *runner, ListLinks links) {
    const Runner::Registration::Links &own = runner->registration().*links;
    if (own.previous)
        (own.previous->registration().*links).next = own.next;
    else
        head = own.next;
    if (own.next)
        (own.next->registration().*links).previous = own.previous;
}

} // namespace

void Machine::unregisterWaiting(Runner *runner) {
    Runner::Registration &was = runner->registration();
    auto unlist = [runner](RunnerList &list) {
        list.erase(std::remove(list.begin(), list.end(), runner), list.end());
    };
    if (was.planAction >= 0) {
        unlink(m_awaitingPlanAction[static_cast<std::size_t>(was.planAction)], runner,
               &Runner::Registration::awaiting);
    } else if (was.kind != WaitKind::None && was.kind != WaitKind::Values) {
        auto &table = m_byName[static_cast<int>(was.kind)];
        auto it = table.find(was.name);
        if (it != table.end()) {
            unlist(it->second);
            if (it->second.empty()) {
                table.erase(it);
            } else if (it->first.data() == was.name.data()) {
                // The key views this runner's own name, which dies with it: another runner
                // waiting under the same name lends its own.
                auto entry = table.extract(it);
                entry.key() = entry.mapped().front()->registration().name;
                table.insert(std::move(entry));
            }
        }
    }
    for (const std::string &path : was.paths) {
        auto it = m_byPath.find(path);
        if (it != m_byPath.end()) {
            unlist(it->second);
            if (it->second.empty())
                m_byPath.erase(it);
        }
    }
    if (was.listed)
        unlink(m_firstListed, runner, &Runner::Registration::inWaitingList);
    was = {};
}

void Machine::updateWaiting(Runner *runner) {
    Runner::Registration &was = runner->registration();
    if (runner->finished()) {
        unregisterWaiting(runner);
        return;
    }
    bool listed = runner->listedAsWaiting();
    WaitKind kind = runner->waitKind();
    std::vector<std::string> paths = runner->expectedPaths();
    bool named = kind != WaitKind::None && kind != WaitKind::Values;
    if (listed == was.listed && kind == was.kind && paths == was.paths
        && (!named || runner->waitName() == was.name))
        return; // waiting as before (an action from await to exec): nothing to move
    unregisterWaiting(runner);
    Runner::Registration &now = runner->registration();
    now.listed = listed;
    now.kind = kind;
    if (named)
        now.name = runner->waitName();
    now.paths = std::move(paths);
    if (now.listed)
        pushFront(m_firstListed, runner, &Runner::Registration::inWaitingList);
    if (now.kind == WaitKind::Action && (now.planAction = planActionIndex(*runner)) >= 0) {
        pushFront(m_awaitingPlanAction[static_cast<std::size_t>(now.planAction)], runner,
                  &Runner::Registration::awaiting);
    } else if (now.kind != WaitKind::None && now.kind != WaitKind::Values) {
        m_byName[static_cast<int>(now.kind)][now.name].push_back(runner);
    }
    for (const std::string &path : now.paths)
        m_byPath[path].push_back(runner);
}

void Machine::forget(Runner *runner) {
    if (runner->onAgenda()) {
        runner->onAgenda() = false;
        for (auto *round : {&m_round, &m_nextRound}) {
            auto it = round->find(&runner->key());
            if (it != round->end() && it->second == runner)
                round->erase(it);
        }
    }
    if (!m_deferred.empty())
        m_deferred.erase(std::remove(m_deferred.begin(), m_deferred.end(), runner),
                         m_deferred.end());
    unregisterWaiting(runner);
}

int Machine::planActionIndex(const Runner &runner) const {
    const ResolvedAction *action = runner.planAction();
    return action && runner.frame().actions == &m_planActions
               ? static_cast<int>(m_planActions.indexOf(action))
               : -1;
}

namespace {

bool inTermOrder(const Runner *a, const Runner *b) {
    return a->key() < b->key();
}

// The one of best and candidate that comes first in term order (best may be null).
Runner *earlier(Runner *best, Runner *candidate) {
    return !best || inTermOrder(candidate, best) ? candidate : best;
}

} // namespace

Runner *Machine::firstAwaiting(const std::string &action) const {
    Runner *best = nullptr;
    if (const ResolvedAction *planAction = m_planActions.find(action)) {
        for (Runner *r = m_awaitingPlanAction[m_planActions.indexOf(planAction)]; r;
             r = r->registration().awaiting.next)
            best = earlier(best, r);
        if (best)
            return best;
    }
    for (Runner *r : waitingFor(WaitKind::Action, action))
        best = earlier(best, r);
    return best;
}

const Machine::RunnerList &Machine::waitingFor(WaitKind kind, const std::string &name) const {
    static const RunnerList kNone;
    if (kind == WaitKind::Values) {
        auto it = m_byPath.find(name);
        return it == m_byPath.end() ? kNone : it->second;
    }
    const auto &table = m_byName[static_cast<int>(kind)];
    auto it = table.find(name);
    return it == table.end() ? kNone : it->second;
}

void Machine::runAgenda() {
    // Rounds until nothing more fires; each round in term order.
    while (!m_round.empty()) {
        m_inRound = true;
        while (!m_round.empty()) {
            auto first = m_round.begin();
            m_cursor = first->first;
            Runner *runner = first->second;
            m_round.erase(first);
            runner->onAgenda() = false;
            if (runner->reductionPending())
                runner->reduce();
            else if (!runner->finished())
                runner->step();
        }
        m_inRound = false;
        std::swap(m_round, m_nextRound);
    }
}

Machine::~Machine() {
    m_graveyard.clear();
    m_root.reset();
}

expr::EvalScope *Machine::newScope() {
    m_scopes.push_back(std::make_unique<expr::EvalScope>());
    return m_scopes.back().get();
}

const ActionTable *Machine::localActions(const lang::ClassDecl *cls) const {
    auto it = m_classActions.find(cls);
    return it == m_classActions.end() ? nullptr : &it->second;
}

const lang::SyncDecl *Machine::syncFor(const lang::Node &par, const lang::ClassDecl *owner) const {
    return lang::syncRulesOf(m_program, par, owner);
}

void Machine::emit(Signal signal) {
    m_observers.signalEmitted(signal);
    m_current->outputs.push_back(std::move(signal));
}

void Machine::emitInternal(Signal signal) {
    m_current->internal.push_back(std::move(signal));
}

void Machine::ignore(const Signal &signal, std::string reason) {
    m_current->ignored.push_back({signal, std::move(reason)});
}

void Machine::setStatus(const std::string &id, NodeStatus status) {
    if (id == kNoNode)
        return; // a checkpoint's (seq nothing) for a finished branch, or a marker
    if (m_status.set(StatusTable::kNoPlace, id, status))
        m_observers.statusChanged(id, status);
}

void Machine::setStatus(const Runner &runner, NodeStatus status) {
    if (runner.place() == StatusTable::kNoPlace || !m_status.byPlace()) {
        setStatus(runner.id(), status);
        return;
    }
    if (m_status.set(runner.place(), runner.id(), status))
        m_observers.statusChanged(runner.id(), status);
}

void Machine::setIterations(const std::string &id, int count) {
    m_iterations[id] = count;
    m_observers.loopIteration(id, count);
}

NodeStatus Machine::status(const std::string &id) const {
    return m_status.get(id);
}

int Machine::iterations(const std::string &id) const {
    auto it = m_iterations.find(id);
    return it == m_iterations.end() ? 0 : it->second;
}

void Machine::launched(ParState *gammaPar, const std::string &action) {
    // γ is a set (semantics.md §10): launched again by a later iteration, it is one member.
    std::vector<std::string> &gamma = gammaPar ? gammaPar->gamma : m_planGamma;
    if (std::find(gamma.begin(), gamma.end(), action) != gamma.end())
        return;
    gamma.push_back(action);
    ++m_running[action];
}

void Machine::stopAll(std::vector<std::string> &gamma) {
    for (const std::string &action : gamma) {
        emit(Signal::qact(action, "end"));
        if (--m_running[action] == 0)
            m_running.erase(action);
    }
    gamma.clear();
}

void Machine::wakeDelayed(ParState &par) {
    // Each removal sends Ract(b, again) to every delayed action of the graph.
    std::vector<ActRunner *> delayed = std::move(par.delayed);
    par.delayed.clear();
    for (ActRunner *runner : delayed)
        if (runner->isDelayed())
            runner->wake();
}

void Machine::startArmedIfComplete(ParState &par, int group) {
    // A member that left the graph no longer counts: its armed partners may now start.
    auto armed = par.armedIn.find(group);
    if (armed == par.armedIn.end() || armed->second == 0)
        return;
    if (m_delivering) {
        // Freed by a rule of phase 1: they start in phase 2, when the agenda reaches them.
        for (const auto &[v, runner] : par.armed)
            if (par.runtime.group(v) == group)
                enqueue(runner);
        return;
    }
    std::vector<int> members;
    for (const auto &[v, runner] : par.armed)
        if (par.runtime.group(v) == group)
            members.push_back(v);
    if (static_cast<int>(members.size()) < par.runtime.membersInGraph(members.front()))
        return;
    par.armedIn.erase(armed);
    std::vector<ActRunner *> starting;
    for (int v : members) {
        starting.push_back(par.armed[v]);
        par.armed.erase(v);
    }
    for (ActRunner *runner : starting)
        runner->startNow();
}

void Machine::leaveGraph(ParState *par, std::string_view action) {
    if (par)
        leaveGraphAt(par, par->runtime.vertexOf(action));
}

void Machine::leaveGraphAt(ParState *par, int v) {
    if (!par)
        return;
    if (!par->runtime.remove(v))
        return; // an action that was no vertex sends nothing
    wakeDelayed(*par);
    startArmedIfComplete(*par, par->runtime.group(v));
}

void Machine::leaveGraphAll(const lang::Node &subtree, const Frame &frame) {
    if (subtree.kind == lang::NodeKind::Act) {
        leaveGraph(frame.graphPar, frame.localName(subtree));
        return;
    }
    if (subtree.kind == lang::NodeKind::Par)
        return; // its actions belong to its own graph
    for (const lang::Node &child : subtree.children)
        leaveGraphAll(child, frame);
}

void Machine::skip(const lang::Node &subtree, const Frame &frame, int place) {
    std::string id = frame.idPrefix + subtree.id;
    if (id != kNoNode
        && m_status.set(m_status.byPlace() ? place : StatusTable::kNoPlace, id,
                        NodeStatus::Skipped))
        m_observers.statusChanged(id, NodeStatus::Skipped);
    if (subtree.kind == lang::NodeKind::Act)
        leaveGraph(frame.graphPar, frame.localName(subtree));
    Frame inner = frame;
    if (subtree.kind == lang::NodeKind::Par)
        inner.graphPar = nullptr;
    StatusTable::ChildHint hint;
    for (std::size_t i = 0; i < subtree.children.size(); ++i)
        skip(subtree.children[i], inner, m_status.childPlace(place, i, hint));
}

const std::vector<const Signal *> &Machine::routed(const Runner *runner) const {
    static const std::vector<const Signal *> kNone;
    int slot = runner->routedSlot();
    return slot < 0 ? kNone : m_routed[static_cast<std::size_t>(slot)];
}

void Machine::routeTo(Runner *runner, const Signal &input) {
    if (runner->routedSlot() < 0) {
        runner->routedSlot() = static_cast<int>(m_receivers.size());
        m_receivers.push_back(runner);
        if (m_routed.size() < m_receivers.size())
            m_routed.emplace_back();
    }
    m_routed[static_cast<std::size_t>(runner->routedSlot())].push_back(&input);
}

void Machine::route(const std::vector<Signal> &inputs) {
    // Routing goes through the waiting registry: an input costs what it reaches.
    auto first = [&](WaitKind kind, const std::string &name) -> Runner * {
        Runner *best = nullptr;
        for (Runner *r : waitingFor(kind, name))
            best = earlier(best, r);
        return best;
    };
    for (const Signal &input : inputs) {
        std::string reason;
        switch (input.kind) {
        case SignalKind::Ract: {
            if (input.word == "again") {
                ignore(input, "Ract(a, again) is internal to the plan");
                break;
            }
            if (input.reason && input.word != "nok" && input.word != "stop") {
                // semantics.md §2: only nok and stop carry a reason.
                ignore(input, "too many arguments");
                break;
            }
            Runner *r = firstAwaiting(input.subject);
            if (!r) {
                ignore(input, m_running.count(input.subject)
                                  ? "'" + input.subject
                                        + "' is a continuous action already launched: the plan "
                                          "stops it itself"
                                  : "action '" + input.subject + "' waits for no answer");
                break;
            }
            if (!r->accepts(input, reason)) {
                ignore(input, reason);
                break;
            }
            if (!routed(r).empty()) {
                const Signal *&earlier =
                    m_routed[static_cast<std::size_t>(r->routedSlot())].front();
                if (input.word == "stop" && earlier->word == "end") {
                    ignore(*earlier, "stop wins over end in one reaction");
                    earlier = &input;
                } else {
                    ignore(input,
                           "an earlier input of this reaction answered '" + input.subject + "'");
                }
                break;
            }
            routeTo(r, input);
            break;
        }
        case SignalKind::Rcond: {
            // Replies go to the nodes asking the same condition in the order they asked.
            Runner *best = nullptr;
            for (Runner *r : waitingFor(WaitKind::Condition, input.subject))
                if (routed(r).empty() && (!best || r->askedAt() < best->askedAt()))
                    best = r;
            if (!best) {
                ignore(input, "no node waits for condition '" + input.subject + "'");
                break;
            }
            if (!best->accepts(input, reason)) {
                ignore(input, reason);
                break;
            }
            routeTo(best, input);
            break;
        }
        case SignalKind::Revent: {
            bool any = false;
            for (Runner *r : waitingFor(WaitKind::Event, input.subject))
                if (routed(r).empty()) {
                    routeTo(r, input);
                    any = true;
                }
            if (!any)
                ignore(input, "no branch awaits event '" + input.subject + "'");
            break;
        }
        case SignalKind::Ralt: {
            Runner *r = first(WaitKind::Alt, input.subject);
            if (!r) {
                ignore(input, "alternative '" + input.subject + "' was not asked");
                break;
            }
            if (!r->accepts(input, reason)) {
                ignore(input, reason);
                break;
            }
            if (!routed(r).empty()) {
                ignore(input, "an earlier input of this reaction chose for alternative '"
                                  + input.subject + "'");
                break;
            }
            routeTo(r, input);
            break;
        }
        case SignalKind::Rval: {
            Runner *best = nullptr;
            for (Runner *r : waitingFor(WaitKind::Values, input.subject)) {
                bool taken = false;
                for (const Signal *s : routed(r))
                    taken = taken || s->subject == input.subject;
                if (!taken && (!best || r->askedAt() < best->askedAt()))
                    best = r;
            }
            if (!best) {
                ignore(input, "nobody asked for *" + input.subject);
                break;
            }
            routeTo(best, input);
            break;
        }
        case SignalKind::Rconfirm:
            ignore(input, "Rconfirm answers the controller's Qconfirm, not the plan");
            break;
        default:
            ignore(input, std::string(signalName(input.kind)) + " is an output, not an input");
        }
    }
}

void Machine::react(const std::vector<Signal> &inputs, Reaction &reaction) {
    reaction.outputs.clear();
    reaction.internal.clear();
    reaction.ignored.clear();
    if (!m_restored.outputs.empty() || !m_restored.internal.empty() || !m_restored.ignored.empty())
        reaction = std::move(m_restored); // recovery: the queries asked again
    m_restored = {};
    // An answer most often sets off one output (the next query, a start): room for as
    // many outputs as inputs spares a reaction answering thousands of them the regrowth of
    // its outputs, each move a signal's strings.
    reaction.outputs.reserve(inputs.size());
    m_current = &reaction;
    ++m_reactionNumber;
    if (!m_root && m_program.plan && !m_completed)
        start();
    if (m_root && !m_completed) {
        // Phase 1: the inputs go to the nodes waiting when the reaction began, in term order.
        route(inputs);
        std::vector<Runner *> receivers = std::move(m_receivers);
        m_receivers.clear();
        std::sort(receivers.begin(), receivers.end(), inTermOrder);
        m_delivering = true;
        for (Runner *r : receivers)
            for (const Signal *s : m_routed[static_cast<std::size_t>(r->routedSlot())])
                r->take(*s);
        m_delivering = false;
        // Phase 1 frees no runner (its reductions wait for phase 2): every receiver is here.
        for (Runner *r : receivers) {
            m_routed[static_cast<std::size_t>(r->routedSlot())].clear();
            r->routedSlot() = -1;
        }
        m_receivers = std::move(receivers);
        m_receivers.clear();
        // Phase 2: the rules that need no input, until nothing more fires.
        std::vector<Runner *> deferred = std::move(m_deferred);
        m_deferred.clear();
        for (Runner *r : deferred)
            enqueue(r);
        runAgenda();
        if (m_rootFinished) {
            // Decision: continuous actions launched outside any par stop with the plan.
            stopAll(m_planGamma);
            m_completed = true;
        }
    } else {
        for (const Signal &input : inputs)
            ignore(input, m_completed ? "the plan has completed" : "there is no plan");
    }
    m_graveyard.clear();
    m_current = nullptr;
}

std::vector<Waiting> Machine::waiting() const {
    std::vector<Waiting> out;
    if (m_completed)
        return out;
    std::vector<Runner *> listed;
    for (Runner *r = m_firstListed; r; r = r->registration().inWaitingList.next)
        listed.push_back(r);
    std::sort(listed.begin(), listed.end(), inTermOrder);
    for (const Runner *runner : listed)
        out.push_back(runner->describeWait());
    return out;
}

} // namespace detail

Interpreter::Interpreter(std::shared_ptr<lang::Program> program)
    : m_machine(std::make_unique<detail::Machine>(std::move(program))) {}

Interpreter::Interpreter(lang::Program program)
    : Interpreter(std::make_shared<lang::Program>(std::move(program))) {}

Result<std::unique_ptr<Interpreter>> Interpreter::resume(std::shared_ptr<lang::Program> checkpoint,
                                                         ResumeMode mode) {
    std::unique_ptr<Interpreter> interpreter(new Interpreter(std::move(checkpoint)));
    Status restored = interpreter->m_machine->restore(mode == ResumeMode::Recovery);
    if (!restored)
        return Result<std::unique_ptr<Interpreter>>::failure(restored.error());
    return Result<std::unique_ptr<Interpreter>>::success(std::move(interpreter));
}

lang::Program Interpreter::checkpoint(std::vector<lang::SExpr> extra) const {
    return m_machine->checkpoint(std::move(extra));
}

long long Interpreter::step() const {
    return m_machine->reactionNumber();
}

EditVerdict Interpreter::verify(const PlanEdit &edit) const {
    return m_machine->verifyEdit(edit);
}

EditVerdict Interpreter::apply(const PlanEdit &edit) {
    return m_machine->applyEdit(edit);
}

Interpreter::~Interpreter() = default;

Reaction Interpreter::react(const std::vector<Signal> &inputs) {
    Reaction reaction;
    m_machine->react(inputs, reaction);
    return reaction;
}

void Interpreter::react(const std::vector<Signal> &inputs, Reaction &into) {
    m_machine->react(inputs, into);
}

bool Interpreter::completed() const {
    return m_machine->completed();
}

bool Interpreter::canMoveWithoutInput() const {
    return m_machine->canMoveWithoutInput();
}

std::vector<Waiting> Interpreter::waiting() const {
    return m_machine->waiting();
}

bool Interpreter::deadlocked() const {
    std::vector<Waiting> all = waiting();
    bool anyDelayed = false;
    for (const Waiting &w : all) {
        if (w.state != "delay" && w.state != "armed")
            return false;
        anyDelayed = anyDelayed || w.state == "delay";
    }
    return anyDelayed;
}

NodeStatus Interpreter::status(const std::string &nodeId) const {
    return m_machine->status(nodeId);
}

int Interpreter::iterations(const std::string &tqNodeId) const {
    return m_machine->iterations(tqNodeId);
}

Subscription Interpreter::observe(InterpreterObserver &observer) {
    return m_machine->observe(observer);
}

} // namespace yalta::exec
