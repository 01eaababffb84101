#include "exec/choice_runners.h"

namespace yalta::exec::detail {

// --- AskingRunner

Params AskingRunner::scopeParams() {
    Params params;
    for (const EvalScope::Bound &bound : m_frame.scope->params()) {
        Result<Value> v = evaluate(*bound.expr, *bound.scope, m_reader.values());
        if (!v) {
            // §3.3: the alarm names the condition or event; the query goes out with null.
            Signal alarm;
            alarm.kind = SignalKind::Qalarm;
            alarm.subject = question().subject;
            alarm.word = "pre";
            alarm.reason = bound.name + ": " + v.error();
            m_machine.emit(std::move(alarm));
            params.push_back({bound.name, Value{}});
            continue;
        }
        params.push_back({bound.name, std::move(v).value()});
    }
    return params;
}

void AskingRunner::ask() {
    std::vector<std::string> paths;
    if (question().kind != SignalKind::Qalt)
        for (const EvalScope::Bound &bound : m_frame.scope->params())
            collectDataPaths(*bound.expr, *bound.scope, paths);
    if (!m_reader.start(std::move(paths))) {
        m_phase = Phase::Asking;
        return;
    }
    m_askedAt = m_machine.nextAskOrder();
    for (const std::string &path : m_reader.paths()) {
        Signal q;
        q.kind = SignalKind::Qval;
        q.subject = path;
        m_machine.emit(std::move(q));
    }
    m_phase = Phase::Reading;
}

bool AskingRunner::sendQuestion() {
    Signal q = question();
    if (q.kind != SignalKind::Qalt)
        q.params = scopeParams();
    m_machine.emit(std::move(q));
    m_askedAt = m_machine.nextAskOrder();
    m_phase = Phase::Await;
    m_machine.setStatus(id(), NodeStatus::Checking);
    return true;
}

void AskingRunner::collectWaiting(std::vector<Runner *> &out) {
    if (m_phase == Phase::Branch && m_branch)
        m_branch->collectWaiting(out);
    else if (m_phase == Phase::Await || m_phase == Phase::Reading)
        out.push_back(this);
}

WaitKind AskingRunner::waitKind() const {
    if (m_phase == Phase::Reading)
        return WaitKind::Values;
    return m_phase == Phase::Await ? answerKind() : WaitKind::None;
}

bool AskingRunner::expectsValue(const std::string &path) const {
    return m_phase == Phase::Reading && m_reader.expects(path);
}

void AskingRunner::take(const Signal &input) {
    if (input.kind == SignalKind::Rval) {
        m_reader.receive(input.subject, input.value);
        if (m_reader.complete())
            m_phase = Phase::Asking;
        return;
    }
    answered(input);
}

// --- CondRunner

CondRunner::CondRunner(Machine &machine, const lang::Node &node, Frame frame)
    : AskingRunner(machine, node, std::move(frame)) {
    m_machine.setStatus(id(), NodeStatus::Running);
}

Signal CondRunner::question() const {
    Signal q;
    q.kind = SignalKind::Qcond;
    q.subject = m_node.guards[m_guard].condition.text;
    return q;
}

const std::string &CondRunner::waitName() const {
    return m_node.guards[m_guard].condition.text;
}

void CondRunner::choose(std::size_t branch) {
    // The other branches can no longer run: skipped, their actions out of the graph.
    for (std::size_t j = m_guard; j < m_node.children.size(); ++j)
        if (j != branch)
            m_machine.skip(m_node.children[j], m_frame);
    m_machine.setStatus(id(), NodeStatus::Running);
    m_branch = makeRunner(m_machine, m_node.children[branch], m_frame);
    m_phase = Phase::Branch;
}

bool CondRunner::sweep() {
    switch (m_phase) {
    case Phase::Next:
        if (m_guard == m_node.children.size()) {
            m_phase = Phase::Done; // the default empty otherwise branch (Cond 4)
            m_machine.setStatus(id(), NodeStatus::Done);
            return true;
        }
        if (m_node.guards[m_guard].isOtherwise()) {
            choose(m_guard); // Cond 4: (condition T) runs its branch at once
            m_branch->sweep();
            return true;
        }
        ask(); // Cond 1
        if (m_phase == Phase::Asking)
            sendQuestion();
        return true;
    case Phase::Asking:
        return sendQuestion();
    case Phase::Branch: {
        bool changed = m_branch->sweep();
        if (m_branch->finished()) {
            m_phase = Phase::Done;
            m_machine.setStatus(id(), NodeStatus::Done);
            return true;
        }
        return changed;
    }
    default:
        return false;
    }
}

bool CondRunner::accepts(const Signal &input, std::string &reason) const {
    if (input.kind == SignalKind::Rval)
        return expectsValue(input.subject);
    if (input.word == "ok" || input.word == "nok")
        return true;
    reason = "a condition is answered ok or nok";
    return false;
}

void CondRunner::answered(const Signal &input) {
    if (input.word == "ok") {
        choose(m_guard); // Cond 2 (ok)
        return;
    }
    m_machine.skip(m_node.children[m_guard],
                   m_frame); // Cond 3: nok drops the branch, the next condition is asked
    ++m_guard;
    m_phase = Phase::Next;
}

Waiting CondRunner::describeWait() const {
    return {id(), "condition", waitName(), "await"};
}

// --- TqRunner

TqRunner::TqRunner(Machine &machine, const lang::Node &node, Frame frame)
    : AskingRunner(machine, node, std::move(frame)) {
    m_machine.setStatus(id(), NodeStatus::Running);
}

Signal TqRunner::question() const {
    Signal q;
    q.kind = SignalKind::Qcond;
    q.subject = m_node.guards.front().condition.text;
    return q;
}

void TqRunner::startIteration() {
    m_machine.setIterations(id(), ++m_iterations);
    m_lastStart = m_machine.reactionNumber();
    m_machine.setStatus(id(), NodeStatus::Running);
    m_branch = makeRunner(m_machine, m_node.children.front(), m_frame);
    m_phase = Phase::Branch;
}

bool TqRunner::sweep() {
    switch (m_phase) {
    case Phase::Next:
        if (m_node.guards.front().isOtherwise()) {
            if (m_lastStart == m_machine.reactionNumber()) {
                m_machine.wantsAnotherReaction(); // one iteration of (tq T) per reaction
                return false;
            }
            startIteration();
            return true;
        }
        ask(); // Tq 1
        if (m_phase == Phase::Asking)
            sendQuestion();
        return true;
    case Phase::Asking:
        return sendQuestion();
    case Phase::Branch: {
        bool changed = m_branch->sweep();
        if (m_branch->finished()) {
            m_branch.reset();
            m_phase = Phase::Next;
            return true;
        }
        return changed;
    }
    default:
        return false;
    }
}

bool TqRunner::accepts(const Signal &input, std::string &reason) const {
    if (input.kind == SignalKind::Rval)
        return expectsValue(input.subject);
    if (input.word == "ok" || input.word == "nok")
        return true;
    reason = "a condition is answered ok or nok";
    return false;
}

void TqRunner::answered(const Signal &input) {
    if (input.word == "ok") {
        startIteration(); // Tq 2
        return;
    }
    // Tq 3: the loop ends; its body's actions leave the graph.
    if (m_iterations == 0)
        m_machine.skip(m_node.children.front(), m_frame);
    else
        m_machine.leaveGraphAll(m_node.children.front(), m_frame);
    m_phase = Phase::Done;
    m_machine.setStatus(id(), NodeStatus::Done);
}

Waiting TqRunner::describeWait() const {
    return {id(), "condition", waitName(), "await"};
}

// --- AltRunner

AltRunner::AltRunner(Machine &machine, const lang::Node &node, Frame frame)
    : AskingRunner(machine, node, std::move(frame))
    , m_path(m_frame.pathPrefix + node.name.text) {
    m_machine.setStatus(id(), NodeStatus::Running);
}

Signal AltRunner::question() const {
    Signal q;
    q.kind = SignalKind::Qalt;
    q.subject = m_path;
    return q;
}

bool AltRunner::sweep() {
    switch (m_phase) {
    case Phase::Next:
        m_phase = Phase::Asking;
        return sendQuestion(); // Alt 1
    case Phase::Branch: {
        bool changed = m_branch->sweep();
        if (m_branch->finished()) {
            m_phase = Phase::Done;
            m_machine.setStatus(id(), NodeStatus::Done);
            return true;
        }
        return changed;
    }
    default:
        return false;
    }
}

bool AltRunner::accepts(const Signal &input, std::string &reason) const {
    long long n = static_cast<long long>(m_node.children.size());
    if (input.branch >= 1 && input.branch <= n)
        return true;
    reason = "alternative " + m_path + " has branches 1 to " + std::to_string(n) + ", not "
             + std::to_string(input.branch);
    return false;
}

void AltRunner::answered(const Signal &input) {
    std::size_t chosen = static_cast<std::size_t>(input.branch - 1);
    for (std::size_t j = 0; j < m_node.children.size(); ++j)
        if (j != chosen)
            m_machine.skip(m_node.children[j], m_frame);
    m_machine.setStatus(id(), NodeStatus::Running);
    m_branch = makeRunner(m_machine, m_node.children[chosen], m_frame); // Alt 2
    m_phase = Phase::Branch;
}

Waiting AltRunner::describeWait() const {
    return {id(), "alt", m_path, "await"};
}

// --- ReactRunner

ReactRunner::ReactRunner(Machine &machine, const lang::Node &node, Frame frame)
    : AskingRunner(machine, node, std::move(frame)) {}

Signal ReactRunner::question() const {
    Signal q;
    q.kind = SignalKind::Qevent;
    q.subject = m_node.name.text;
    return q;
}

bool ReactRunner::sweep() {
    switch (m_phase) {
    case Phase::Next:
        ask(); // React 1
        if (m_phase == Phase::Asking)
            sendQuestion();
        return true;
    case Phase::Asking:
        return sendQuestion();
    default:
        return false;
    }
}

bool ReactRunner::accepts(const Signal &input, std::string &reason) const {
    if (input.kind == SignalKind::Rval)
        return expectsValue(input.subject);
    (void)reason;
    return true;
}

void ReactRunner::answered(const Signal &) {
    m_phase = Phase::Done; // React 2
    m_machine.setStatus(id(), NodeStatus::Done);
}

Waiting ReactRunner::describeWait() const {
    return {id(), "event", m_node.name.text, "await"};
}

} // namespace yalta::exec::detail
