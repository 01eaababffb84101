#include "exec/choice_runners.h"

namespace yalta::exec::detail {

// --- AskingRunner

expr::Params AskingRunner::scopeParams() {
    expr::Params params;
    for (const expr::EvalScope::Bound &bound : m_frame.scope->params()) {
        Result<expr::Value> v = expr::evaluate(*bound.expr, *bound.scope, m_reader.values());
        if (!v) {
            // §3.3: the alarm names the condition or event; the query goes out with null.
            Signal alarm;
            alarm.kind = SignalKind::Qalarm;
            alarm.subject = question().subject;
            alarm.word = "pre";
            alarm.reason = bound.name + ": " + v.error();
            m_machine.emit(std::move(alarm));
            params.push_back({bound.name, expr::Value{}});
            continue;
        }
        params.push_back({bound.name, std::move(v).value()});
    }
    return params;
}

void AskingRunner::ask() {
    std::vector<std::string> paths;
    if (question().kind != SignalKind::Qalt)
        for (const expr::EvalScope::Bound &bound : m_frame.scope->params())
            collectDataPaths(*bound.expr, *bound.scope, paths);
    if (!m_reader.start(std::move(paths))) {
        sendQuestion();
        return;
    }
    m_askedAt = m_reader.ask(m_machine);
    setPhase(Phase::Reading);
}

void AskingRunner::sendQuestion() {
    Signal q = question();
    if (q.kind != SignalKind::Qalt)
        q.params = scopeParams();
    m_machine.emit(std::move(q));
    m_askedAt = m_machine.nextAskOrder();
    setPhase(Phase::Await);
    m_machine.setStatus(*this, NodeStatus::Checking);
}

Signal AskingRunner::question() const {
    Signal q;
    q.kind = questionKind();
    q.subject = waitName();
    return q;
}

void AskingRunner::step() {
    if (m_phase == Phase::Next)
        next();
}

bool AskingRunner::accepts(const Signal &input, std::string &reason) const {
    if (input.kind == SignalKind::Rval)
        return m_phase == Phase::Reading && m_reader.expects(input.subject);
    return acceptsAnswer(input, reason);
}

bool AskingRunner::isConditionAnswer(const Signal &input, std::string &reason) {
    if (input.word == "ok" || input.word == "nok")
        return true;
    reason = "a condition is answered ok or nok";
    return false;
}

void AskingRunner::setPhase(Phase phase) {
    m_phase = phase;
    waitChanged();
}

void AskingRunner::runBranch(const lang::Node &branch, std::uint32_t slot) {
    m_machine.setStatus(*this, NodeStatus::Running);
    setPhase(Phase::Branch);
    m_branch = makeRunner(m_machine, branch, m_frame, this, childKey(slot));
    m_branch->begin();
}

void AskingRunner::childFinished(Runner &) {
    m_machine.bury(std::move(m_branch));
    branchDone();
}

void AskingRunner::branchDone() {
    setPhase(Phase::Done);
    m_machine.setStatus(*this, NodeStatus::Done);
    finish();
}

WaitKind AskingRunner::waitKind() const {
    if (m_phase == Phase::Reading)
        return WaitKind::Values;
    return m_phase == Phase::Await ? answerKind() : WaitKind::None;
}

std::vector<std::string> AskingRunner::expectedPaths() const {
    std::vector<std::string> paths;
    if (m_phase == Phase::Reading)
        for (const std::string &path : m_reader.paths())
            if (m_reader.expects(path))
                paths.push_back(path);
    return paths;
}

void AskingRunner::take(const Signal &input) {
    if (input.kind == SignalKind::Rval) {
        m_reader.receive(input.subject, input.value);
        if (m_reader.complete())
            sendQuestion(); // the consuming rule's output, in this phase (§3)
        else
            waitChanged();
        return;
    }
    answered(input);
}

// --- CondRunner

CondRunner::CondRunner(
    Machine &machine, const lang::Node &node, Frame frame, Runner *parent, TermKey key)
    : AskingRunner(machine, node, std::move(frame), parent, std::move(key)) {
    m_machine.setStatus(*this, NodeStatus::Running);
}

const std::string &CondRunner::waitName() const {
    return m_node.guards[m_guard].condition.text;
}

void CondRunner::choose(std::size_t branch) {
    // The other branches can no longer run: skipped, their actions out of the graph.
    for (std::size_t j = m_guard; j < m_node.children.size(); ++j)
        if (j != branch)
            m_machine.skip(m_node.children[j], m_frame, placeOfChild(m_node.children[j]));
    runBranch(m_node.children[branch], static_cast<std::uint32_t>(branch));
}

void CondRunner::next() {
    if (m_guard == m_node.children.size()) {
        branchDone(); // the default empty otherwise branch (Cond 4)
        return;
    }
    if (m_node.guards[m_guard].isOtherwise()) {
        choose(m_guard); // Cond 4: (condition T) runs its branch at once
        return;
    }
    ask(); // Cond 1
}

bool CondRunner::acceptsAnswer(const Signal &input, std::string &reason) const {
    return isConditionAnswer(input, reason);
}

void CondRunner::answered(const Signal &input) {
    if (input.word == "ok") {
        choose(m_guard); // Cond 2
        return;
    }
    // Cond 3: nok drops the branch; the next condition is asked.
    m_machine.skip(m_node.children[m_guard], m_frame, placeOfChild(m_node.children[m_guard]));
    ++m_guard;
    setPhase(Phase::Next);
    schedule();
}

Waiting CondRunner::describeWait() const {
    return {id(), "condition", waitName(), waitState()};
}

// --- TqRunner

TqRunner::TqRunner(
    Machine &machine, const lang::Node &node, Frame frame, Runner *parent, TermKey key)
    : AskingRunner(machine, node, std::move(frame), parent, std::move(key))
    , m_base(m_key) {
    m_machine.setStatus(*this, NodeStatus::Running);
}

void TqRunner::startIteration() {
    m_machine.setIterations(id(), ++m_iterations);
    m_lastStart = m_machine.reactionNumber();
    m_machine.forget(this);
    m_key = m_base;
    runBranch(m_node.children.front(), bodySlot());
}

void TqRunner::next() {
    if (!m_node.guards.front().isOtherwise()) {
        ask(); // Tq 1
        return;
    }
    if (m_lastStart == m_machine.reactionNumber()) {
        m_machine.defer(this); // one iteration of (tq T) per reaction
        return;
    }
    startIteration();
}

void TqRunner::branchDone() {
    // (seq S (tq c S)): the loop stands after its iteration in term order, so it asks
    // again when the sweep reaches it, in this round (semantics.md §3).
    setPhase(Phase::Next);
    m_machine.forget(this);
    m_key = m_base;
    m_key.push_back(bodySlot() + 1);
    schedule();
}

bool TqRunner::acceptsAnswer(const Signal &input, std::string &reason) const {
    return isConditionAnswer(input, reason);
}

void TqRunner::answered(const Signal &input) {
    if (input.word == "ok") {
        startIteration(); // Tq 2
        return;
    }
    // Tq 3: the loop ends; its body's actions leave the graph.
    if (m_iterations == 0)
        m_machine.skip(m_node.children.front(), m_frame, placeOfChild(m_node.children.front()));
    else
        m_machine.leaveGraphAll(m_node.children.front(), m_frame);
    AskingRunner::branchDone();
}

Waiting TqRunner::describeWait() const {
    return {id(), "condition", waitName(), waitState()};
}

// --- AltRunner

AltRunner::AltRunner(
    Machine &machine, const lang::Node &node, Frame frame, Runner *parent, TermKey key)
    : AskingRunner(machine, node, std::move(frame), parent, std::move(key))
    , m_path(m_frame.pathOf(node)) {
    m_machine.setStatus(*this, NodeStatus::Running);
}

void AltRunner::next() {
    sendQuestion(); // Alt 1
}

bool AltRunner::acceptsAnswer(const Signal &input, std::string &reason) const {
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
            m_machine.skip(m_node.children[j], m_frame, placeOfChild(m_node.children[j]));
    runBranch(m_node.children[chosen], static_cast<std::uint32_t>(chosen)); // Alt 2
}

Waiting AltRunner::describeWait() const {
    return {id(), "alt", m_path, "await"};
}

// --- ReactRunner

ReactRunner::ReactRunner(
    Machine &machine, const lang::Node &node, Frame frame, Runner *parent, TermKey key)
    : AskingRunner(machine, node, std::move(frame), parent, std::move(key)) {}

void ReactRunner::next() {
    ask(); // React 1
}

bool ReactRunner::acceptsAnswer(const Signal &, std::string &) const {
    return true; // the first occurrence of the event
}

void ReactRunner::answered(const Signal &) {
    branchDone(); // React 2
}

Waiting ReactRunner::describeWait() const {
    return {id(), "event", m_node.name.text, waitState()};
}

} // namespace yalta::exec::detail
