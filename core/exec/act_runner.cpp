#include "exec/act_runner.h"

namespace yalta::exec::detail {

ActRunner::ActRunner(
    Machine &machine, const lang::Node &node, Frame frame, Runner *parent, TermKey key)
    : Runner(machine, node, std::move(frame), parent, std::move(key)) {
    // In a checkpoint's body the name is already a path; otherwise the prefix makes it one.
    m_path = m_frame.pathOf(m_node);
    if ((m_resolved = m_frame.actions->find(localName()))) {
        m_decl = m_resolved->decl;
        m_class = m_resolved->cls;
    }
}

const ResolvedAction *ActRunner::planAction() const {
    // The main plan's own actions: their paths are their names.
    return m_frame.owner || !m_frame.pathPrefix.empty() ? nullptr : m_resolved;
}

int ActRunner::vertex() const {
    if (!m_frame.graphPar)
        return -1;
    // Looked up by name once per graph: an online edit gives the par a new one.
    if (m_vertexGraph != m_frame.graphPar->graphNumber) {
        m_vertex = m_frame.graphPar->runtime.vertexOf(localName());
        m_vertexGraph = m_frame.graphPar->graphNumber;
    }
    return m_vertex;
}

bool ActRunner::ready() const {
    int v = vertex();
    return v < 0 || m_frame.graphPar->runtime.ready(v);
}

void ActRunner::setState(State state) {
    m_state = state;
    waitChanged();
    switch (state) {
    case State::Nil:
        m_machine.setStatus(*this, NodeStatus::Pending);
        break;
    case State::Delay:
        m_machine.setStatus(*this, NodeStatus::Delayed);
        break;
    case State::Reading:
    case State::Await:
        m_machine.setStatus(*this, NodeStatus::Checking);
        break;
    case State::Armed:
        m_machine.setStatus(*this, NodeStatus::Armed);
        break;
    case State::Exec:
    case State::Body:
        m_machine.setStatus(*this, NodeStatus::Running);
        break;
    case State::Trap:
        m_machine.setStatus(*this, NodeStatus::Trapped);
        break;
    case State::Final:
        break;
    case State::Done:
        // A continuous action stays running once launched, until it is stopped.
        if (!m_class || m_class->kind != lang::ClassKind::Continuous)
            m_machine.setStatus(*this, NodeStatus::Done);
        break;
    }
}

expr::Params ActRunner::evaluatedParams(std::string &error) const {
    expr::Params params;
    for (const lang::Binding &actual : m_decl->actuals) {
        Result<expr::Value> v = expr::evaluate(actual.value, *m_frame.scope, m_reader.values());
        if (!v) {
            error = actual.name.text + ": " + v.error();
            return {};
        }
        params.push_back({actual.name.text, std::move(v).value()});
    }
    return params;
}

void ActRunner::step() {
    switch (m_state) {
    case State::Nil:
        if (!m_decl || !m_class || !m_class->kind
            || (m_class->kind == lang::ClassKind::Composite && !m_class->body)) {
            // Only a program the checker refused gets here (the interpreter trusts it):
            // the action traps with the reason instead of running undefined.
            trap(Trapped::ByPrecondition, "pre",
                 "'" + m_path + "' has no declaration with a known class (or no body)");
            return;
        }
        // ActAtom 1 / 2: ready? Qact(a, pre, prem ρ), await : delay.
        if (!ready()) {
            setState(State::Delay);
            m_frame.graphPar->delayed.push_back(this);
            return;
        }
        if (!readFirst(Purpose::Pre))
            proceed(Purpose::Pre);
        return;
    case State::Final:
        if (!readFirst(Purpose::Effet))
            proceed(Purpose::Effet);
        return;
    case State::Armed:
        // Freed in phase 1 by a partner leaving the graph: the group starts now.
        m_machine.startArmedIfComplete(*m_frame.graphPar,
                                       m_frame.graphPar->runtime.group(vertex()));
        return;
    default:
        return;
    }
}

bool ActRunner::readFirst(Purpose purpose) {
    std::vector<std::string> paths;
    for (const lang::Binding &actual : m_decl->actuals)
        collectDataPaths(actual.value, *m_frame.scope, paths);
    if (!m_reader.start(std::move(paths)))
        return false;
    // §3.3: the data the parameters read are asked first, once per path.
    m_readingFor = purpose;
    m_askedAt = m_reader.ask(m_machine);
    setState(State::Reading);
    return true;
}

void ActRunner::proceed(Purpose purpose) {
    std::string error;
    expr::Params params = evaluatedParams(error);
    if (!error.empty()) {
        trap(Trapped::ByPrecondition, "pre", error);
        return;
    }
    m_params = std::move(params);
    switch (purpose) {
    case Purpose::Pre:
        m_machine.emit(Signal::qact(m_path, "pre", m_params));
        m_askedAt = m_machine.nextAskOrder();
        setState(State::Await);
        return;
    case Purpose::Start:
        passed();
        return;
    case Purpose::Effet:
        finishAction();
        return;
    case Purpose::Back:
        m_machine.emit(Signal::qact(m_path, "back", m_params)); // ActAtom 9
        setState(State::Exec);
        return;
    case Purpose::Launch:
        // ActCont 6: reduces as if launched: effects applied, into γ, no start signal.
        m_machine.emit(Signal::qact(m_path, "effet", m_params));
        launch();
        return;
    }
}

void ActRunner::childFinished(Runner &) {
    // ActComp: (seq BODY (act ActComp a final)): final stands after BODY in term order,
    // so it fires when the sweep reaches it, in this round (semantics.md §3).
    m_machine.bury(std::move(m_body));
    m_machine.forget(this);
    m_key = childKey(1);
    setState(State::Final);
    schedule();
}

// ActAtom 7 / ActComp 5: final -> Qact(a, effet, prem ρ), leave G, again to the delayed.
void ActRunner::finishAction() {
    m_machine.emit(Signal::qact(m_path, "effet", m_params));
    setState(State::Done);
    m_machine.leaveGraphAt(m_frame.graphPar, vertex());
    finish();
}

void ActRunner::passed() {
    int v = vertex();
    if (v >= 0 && m_frame.graphPar->runtime.inGraph(v)) {
        GraphRuntime &graph = m_frame.graphPar->runtime;
        if (graph.membersInGraph(v) > 1) {
            // Decision (simultaneous start): wait armed until every partner has passed.
            ParState &par = *m_frame.graphPar;
            par.armed[v] = this;
            if (++par.armedIn[graph.group(v)] < graph.membersInGraph(v)) {
                setState(State::Armed);
                return;
            }
            std::vector<ActRunner *> group;
            for (int m : graph.groupMembers(v)) {
                group.push_back(par.armed[m]);
                par.armed.erase(m);
            }
            par.armedIn.erase(graph.group(v));
            for (ActRunner *member : group)
                member->startNow();
            return;
        }
    }
    startNow();
}

void ActRunner::startNow() {
    if (!m_class)
        return;
    switch (*m_class->kind) {
    case lang::ClassKind::Atomic:
        // ActAtom 3: Qact(a, start, prem ρ), exec.
        m_machine.emit(Signal::qact(m_path, "start", m_params));
        setState(State::Exec);
        return;
    case lang::ClassKind::Continuous: {
        // ActCont: start, then its effects at once; it leaves the graph and joins γ.
        m_machine.emit(Signal::qact(m_path, "start", m_params));
        m_machine.emit(Signal::qact(m_path, "effet", m_params));
        launch();
        return;
    }
    case lang::ClassKind::Composite: {
        // ActComp 3: push the class's parameter set, expand the body; no start signal.
        m_body = makeRunner(m_machine, *m_class->body, bodyFrame(), this, childKey(0));
        setState(State::Body);
        m_body->begin();
        return;
    }
    }
}

Frame ActRunner::bodyFrame() {
    m_bodyScope = m_machine.newScope();
    for (const lang::Binding &actual : m_decl->actuals)
        m_bodyScope->bind(actual.name.text, &actual.value, m_frame.scope);
    Frame body;
    body.scope = m_bodyScope;
    body.graphPar = nullptr; // the body's actions are no vertices of the outer graph
    body.gammaPar = m_frame.gammaPar;
    body.pathPrefix = m_path + ".";
    body.idPrefix = id() + ":";
    body.actions = m_machine.localActions(m_class);
    body.owner = m_class;
    return body;
}

void ActRunner::trap(Trapped cause,
                     const std::string &word,
                     const std::optional<std::string> &reason) {
    alarm(word, reason);
    m_trapped = cause;
    m_trapReason = reason;
    setState(State::Trap);
}

void ActRunner::alarm(const std::string &word, const std::optional<std::string> &reason) {
    Signal alarm;
    alarm.kind = SignalKind::Qalarm;
    alarm.subject = m_path;
    alarm.word = word;
    alarm.reason = reason;
    m_machine.emit(std::move(alarm));
}

void ActRunner::launch() {
    // A continuous action reduces once launched: it leaves the graph and joins γ.
    setState(State::Done);
    m_machine.setStatus(*this, NodeStatus::Running);
    m_machine.launched(m_frame.gammaPar, m_path);
    m_machine.leaveGraphAt(m_frame.graphPar, vertex());
    finish();
}

void ActRunner::wake() {
    m_machine.emitInternal(Signal::ract(m_path, "again"));
    setState(State::Nil);
    schedule();
}

void ActRunner::recheck() {
    setState(State::Nil);
    schedule();
}

bool ActRunner::listedAsWaiting() const {
    return waitKind() != WaitKind::None || m_state == State::Delay || m_state == State::Armed;
}

std::vector<std::string> ActRunner::expectedPaths() const {
    std::vector<std::string> paths;
    if (m_state == State::Reading)
        for (const std::string &path : m_reader.paths())
            if (m_reader.expects(path))
                paths.push_back(path);
    return paths;
}

WaitKind ActRunner::waitKind() const {
    switch (m_state) {
    case State::Reading:
        return WaitKind::Values;
    case State::Await:
    case State::Exec:
    case State::Trap:
        return WaitKind::Action;
    default:
        return WaitKind::None;
    }
}

bool ActRunner::accepts(const Signal &input, std::string &reason) const {
    if (input.kind == SignalKind::Rval)
        return m_state == State::Reading && m_reader.expects(input.subject);
    const std::string &w = input.word;
    bool composite = m_class && m_class->kind == lang::ClassKind::Composite;
    if (w == "ok" || w == "nok") {
        if (m_state == State::Await)
            return true;
        reason = "'" + m_path + "' is not checking its preconditions";
    } else if (w == "end" || w == "stop") {
        if (m_state == State::Exec)
            return true;
        reason = "'" + m_path + "' is not running";
    } else if (w == "redo" || w == "terminate") {
        if (m_state == State::Trap)
            return true;
        reason = "'" + m_path + "' is not trapped";
    } else if (w == "back") {
        if (m_state != State::Trap)
            reason = "'" + m_path + "' is not trapped";
        else if (m_trapped == Trapped::ByPrecondition)
            reason = "back is refused after a precondition failure of '" + m_path
                     + "' (redo or terminate it)";
        else if (composite)
            reason = "a composite action cannot go back";
        else
            return true;
    } else {
        reason = "'" + w + "' is no answer to an action";
    }
    return false;
}

void ActRunner::take(const Signal &input) {
    if (input.kind == SignalKind::Rval) {
        m_reader.receive(input.subject, input.value);
        if (m_reader.complete())
            proceed(m_readingFor); // the consuming rule's output, in this phase (§3)
        else
            waitChanged();
        return;
    }
    const std::string &w = input.word;
    if (w == "ok") {
        // A composite sends no start: its parameters are read by its body as it asks.
        if (m_class && m_class->kind == lang::ClassKind::Composite)
            passed();
        else if (!readFirst(Purpose::Start))
            proceed(Purpose::Start);
    } else if (w == "nok") {
        trap(Trapped::ByPrecondition, "pre", input.reason); // ActAtom 4
    } else if (w == "end") {
        setState(State::Final); // ActAtom 5
        schedule();
    } else if (w == "stop") {
        trap(Trapped::ByStop, "interrupt", input.reason); // ActAtom 6
    } else if (w == "redo") {
        m_reader.reset();
        setState(State::Nil); // ActAtom 8
        schedule();
    } else if (w == "back") {
        if (!readFirst(Purpose::Back))
            proceed(Purpose::Back);
    } else if (w == "terminate") {
        if (m_class && m_class->kind == lang::ClassKind::Continuous) {
            if (!readFirst(Purpose::Launch))
                proceed(Purpose::Launch);
        } else {
            setState(State::Final); // ActAtom 10
            schedule();
        }
    }
}

Waiting ActRunner::describeWait() const {
    const char *state = "nil";
    switch (m_state) {
    case State::Delay:
        state = "delay";
        break;
    case State::Reading:
        state = "values"; // cli.md §3: waiting for Rval, whatever it reads them for
        break;
    case State::Await:
        state = "await";
        break;
    case State::Armed:
        state = "armed";
        break;
    case State::Exec:
        state = "exec";
        break;
    case State::Trap:
        state = "trap";
        break;
    default:
        break;
    }
    return {id(), "action", m_path, state};
}

} // namespace yalta::exec::detail
