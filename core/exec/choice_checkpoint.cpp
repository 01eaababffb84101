// The asking nodes' part of a checkpoint (semantics.md §8): a node awaiting its answer
// carries `await` in the residual term; a cond or alt that chose a branch has reduced to
// it; a loop running an iteration is (seq BODY (tq c S)).

#include "exec/choice_runners.h"
#include "exec/sexpr_codec.h"

namespace yalta::exec::detail {

// --- AskingRunner

lang::Node AskingRunner::residual(CheckpointOut &out) const {
    switch (m_phase) {
    case Phase::Reading:
    case Phase::Await:
        out.attribute(id(), formExpr("asked", {numberExpr(static_cast<double>(m_askedAt))}));
        if (m_phase == Phase::Reading)
            out.attribute(id(), m_reader.toExpr());
        return askingTerm();
    case Phase::Branch:
        if (m_branch)
            return runningTerm(out);
        break;
    case Phase::Next:
        out.attribute(id(), formExpr("deferred")); // a (tq T) waiting for the next reaction
        break;
    case Phase::Done:
        break;
    }
    return pendingTerm(m_node, m_frame);
}

lang::Node AskingRunner::runningTerm(CheckpointOut &out) const {
    lang::Node branch = m_branch->residual(out);
    out.attribute(m_branch->id(), formExpr("ends", {stringExpr(id())}));
    return branch;
}

void AskingRunner::restore(CheckpointIn &in) {
    if (awaitsInTerm())
        restoreAwaiting(in);
    else
        restoreIdle(in);
}

void AskingRunner::restoreAwaiting(CheckpointIn &in) {
    if (std::optional<long long> asked = in.integerAttribute(id(), "asked"))
        m_askedAt = *asked;
    const lang::SExpr *read = in.attribute(id(), "read");
    m_reader.restore(read, in);
    setPhase(read ? Phase::Reading : Phase::Await);
    if (!in.recovery)
        return;
    // Recovery: the question is asked again, its data read again first.
    m_reader.reset();
    setPhase(Phase::Next);
    next();
}

// --- CondRunner

lang::Node CondRunner::askingTerm() const {
    lang::Node cond = pendingTerm(m_node, m_frame);
    cond.guards.erase(cond.guards.begin(), cond.guards.begin() + static_cast<long>(m_guard));
    cond.children.erase(cond.children.begin(), cond.children.begin() + static_cast<long>(m_guard));
    for (lang::Guard &guard : cond.guards)
        guard.state = lang::State::Nil;
    if (!cond.guards.empty())
        cond.guards.front().state = lang::State::Await;
    return cond;
}

bool CondRunner::awaitsInTerm() const {
    return !m_node.guards.empty() && m_node.guards.front().state == lang::State::Await;
}

// --- TqRunner

// The loop's own count of iterations: a loop started again (by an outer loop's next
// iteration) counts from 0, though its id's count, which the monitor shows, is the last
// run's.
lang::Node TqRunner::residual(CheckpointOut &out) const {
    if (m_phase != Phase::Done)
        out.attribute(id(), formExpr("iterations", {numberExpr(m_iterations)}));
    return AskingRunner::residual(out);
}

void TqRunner::restore(CheckpointIn &in) {
    if (std::optional<long long> own = in.integerAttribute(id(), "iterations"))
        m_iterations = static_cast<int>(*own);
    else if (awaitsInTerm() || m_runningIteration || in.attribute(id(), "deferred"))
        m_iterations = m_machine.iterations(id()); // a checkpoint that does not say
    AskingRunner::restore(in);
}

lang::Node TqRunner::askingTerm() const {
    lang::Node tq = pendingTerm(m_node, m_frame);
    tq.guards.front().state = lang::State::Await;
    return tq;
}

lang::Node TqRunner::runningTerm(CheckpointOut &out) const {
    lang::Node loop = pendingTerm(m_node, m_frame);
    loop.guards.front().state = lang::State::Nil;
    lang::Node marker = lang::Node::seq({m_branch->residual(out), std::move(loop)});
    marker.pos = m_node.pos;
    marker.id = kNoNode;
    return marker;
}

bool TqRunner::awaitsInTerm() const {
    return m_node.guards.front().state == lang::State::Await;
}

void TqRunner::restoreIdle(CheckpointIn &in) {
    if (m_runningIteration) {
        if (m_iterations < 1)
            return in.fail(std::to_string(m_node.pos.line) + ":" + std::to_string(m_node.pos.column)
                           + ": the loop " + id()
                           + " runs an iteration but (loops ...) gives it none");
        setPhase(Phase::Branch);
        m_branch =
            residualRunner(m_machine, *m_runningIteration, m_frame, this, childKey(bodySlot()));
        m_branch->restore(in);
        return;
    }
    if (in.attribute(id(), "deferred")) {
        m_machine.defer(this); // its next iteration starts with the next reaction
        return;
    }
    begin();
}

// --- AltRunner

lang::Node AltRunner::askingTerm() const {
    lang::Node alt = pendingTerm(m_node, m_frame);
    alt.state = lang::State::Await;
    return alt;
}

bool AltRunner::awaitsInTerm() const {
    return m_node.state == lang::State::Await;
}

// --- ReactRunner

lang::Node ReactRunner::askingTerm() const {
    lang::Node react = pendingTerm(m_node, m_frame);
    react.state = lang::State::Await;
    return react;
}

bool ReactRunner::awaitsInTerm() const {
    return m_node.state == lang::State::Await;
}

} // namespace yalta::exec::detail
