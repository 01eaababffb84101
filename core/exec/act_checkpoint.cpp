// An action's part of a checkpoint (semantics.md §8): its state in the residual term,
// and beside it the order it asked in, its evaluated parameters, what it has read and
// how it was trapped.

#include "exec/act_runner.h"
#include "exec/sexpr_codec.h"

namespace yalta::exec::detail {

using lang::SExpr;

namespace {

// The signals an action reads its data for, by ActRunner::Purpose.
const char *const kPurposeNames[] = {"pre", "start", "effet", "back", "launch"};

// The term state of an action reading its data: the state before the rule it reads for
// (await for pre and start, final for effet, trap for back and a terminated launch).
lang::State readingTermState(int purpose) {
    switch (purpose) {
    case 0:
    case 1:
        return lang::State::Await;
    case 2:
        return lang::State::Final;
    default:
        return lang::State::Trap;
    }
}

lang::State termState(bool delay, bool armed, bool exec, bool trap, bool await) {
    if (delay)
        return lang::State::Delay;
    if (armed)
        return lang::State::Armed;
    if (exec)
        return lang::State::Exec;
    if (trap)
        return lang::State::Trap;
    return await ? lang::State::Await : lang::State::Nil;
}

std::string nodePlace(const lang::Node &node) {
    return std::to_string(node.pos.line) + ":" + std::to_string(node.pos.column) + ": ";
}

} // namespace

lang::Node ActRunner::residual(CheckpointOut &out) const {
    lang::Node act;
    act.kind = lang::NodeKind::Act;
    act.pos = m_node.pos;
    act.id = id();
    act.actType = m_node.actType;
    act.name.text = m_path;
    bool reading = m_state == State::Reading;
    int purpose = static_cast<int>(m_readingFor);
    act.state = reading ? readingTermState(purpose)
                        : termState(m_state == State::Delay, m_state == State::Armed,
                                    m_state == State::Exec, m_state == State::Trap,
                                    m_state == State::Await);
    if (m_state != State::Nil && m_state != State::Delay)
        out.attribute(id(), formExpr("asked", {numberExpr(static_cast<double>(m_askedAt))}));
    if (reading) {
        out.attribute(id(), m_reader.toExpr());
        if (m_readingFor != Purpose::Pre)
            out.attribute(id(), formExpr("reading", {symbolExpr(kPurposeNames[purpose])}));
    } else if (m_state != State::Nil && m_state != State::Delay) {
        out.attribute(id(), formExpr("params", {paramsExpr(m_params)}));
    }
    bool trapped =
        m_state == State::Trap
        || (reading && (m_readingFor == Purpose::Back || m_readingFor == Purpose::Launch));
    if (trapped) {
        std::vector<SExpr> trap{symbolExpr(m_trapped == Trapped::ByStop ? "interrupt" : "pre")};
        if (m_trapReason)
            trap.push_back(stringExpr(*m_trapReason));
        out.attribute(id(), formExpr("trap", std::move(trap)));
    }
    if (m_state != State::Body && m_state != State::Final)
        return act;
    // (seq BODY (act ActComp a final)): the composite whose body runs.
    act.state = lang::State::Final;
    lang::Node marker = lang::Node::seq();
    marker.pos = m_node.pos;
    marker.id = kNoNode;
    if (m_body)
        marker.children.push_back(m_body->residual(out));
    marker.children.push_back(std::move(act));
    return marker;
}

void ActRunner::restoreExtras(CheckpointIn &in) {
    if (std::optional<long long> asked = in.integerAttribute(id(), "asked"))
        m_askedAt = *asked;
    if (const SExpr *params = in.attribute(id(), "params")) {
        Result<expr::Params> read =
            params->items.size() == 2
                ? paramsFromExpr(params->items[1])
                : Result<expr::Params>::failure(nodePlace(m_node) + "expected (params (...))");
        if (!read)
            return in.fail(read.error());
        m_params = read.value();
    }
}

void ActRunner::restoreTrapCause(CheckpointIn &in) {
    const SExpr *trap = in.attribute(id(), "trap");
    m_trapped = Trapped::ByPrecondition;
    if (trap && trap->items.size() >= 2 && trap->items[1].kind == SExpr::Kind::Symbol)
        m_trapped = trap->items[1].text == "interrupt" ? Trapped::ByStop : Trapped::ByPrecondition;
    if (trap && trap->items.size() >= 3 && trap->items[2].kind == SExpr::Kind::String)
        m_trapReason = trap->items[2].text;
}

bool ActRunner::restoreReading(CheckpointIn &in) {
    const SExpr *reading = in.attribute(id(), "reading");
    if (!reading)
        return false;
    int purpose = -1;
    if (reading->items.size() == 2 && reading->items[1].kind == SExpr::Kind::Symbol)
        for (int p = 1; p < 5; ++p)
            if (reading->items[1].text == kPurposeNames[p])
                purpose = p;
    if (purpose < 0 || readingTermState(purpose) != m_node.state) {
        in.fail(nodePlace(m_node)
                + "expected (reading start|effet|back|launch) that fits the "
                  "action's state "
                + lang::stateName(m_node.state));
        return true;
    }
    if (purpose >= 3)
        restoreTrapCause(in);
    m_readingFor = static_cast<Purpose>(purpose);
    m_reader.restore(in.attribute(id(), "read"), in);
    setState(State::Reading);
    if (in.recovery) {
        // Recovery: the values are asked again, all of them.
        std::vector<std::string> paths = m_reader.paths();
        m_reader.start(std::move(paths));
        m_askedAt = m_reader.ask(m_machine);
    }
    return true;
}

void ActRunner::restore(CheckpointIn &in) {
    if (m_node.state == lang::State::Nil) {
        begin();
        return;
    }
    if (!m_decl || !m_class || !m_class->kind)
        return in.fail(nodePlace(m_node) + "'" + m_path
                       + "' has no declaration with a known class");
    bool composite = m_class->kind == lang::ClassKind::Composite;
    restoreExtras(in);
    if (restoreReading(in))
        return;
    ParState *par = m_frame.graphPar;
    switch (m_node.state) {
    case lang::State::Delay:
        if (!par)
            return in.fail(nodePlace(m_node) + "'" + m_path + "' is delayed outside any par");
        setState(State::Delay);
        par->delayed.push_back(this);
        if (in.recovery)
            recheck(); // recovery: readiness is checked again
        return;
    case lang::State::Await:
        if (const SExpr *read = in.attribute(id(), "read")) {
            m_reader.restore(read, in);
            setState(State::Reading);
        } else {
            setState(State::Await);
        }
        if (!in.recovery)
            return;
        if (m_state == State::Reading) {
            m_reader.reset();
            setState(State::Nil); // read again, from the start
            schedule();
            return;
        }
        m_machine.emit(Signal::qact(m_path, "pre", m_params));
        m_askedAt = m_machine.nextAskOrder();
        return;
    case lang::State::Armed: {
        int v = vertex();
        if (!par || !par->runtime.inGraph(v))
            return in.fail(nodePlace(m_node) + "'" + m_path
                           + "' is armed but no vertex of its par's graph");
        par->armed[v] = this;
        ++par->armedIn[par->runtime.group(v)];
        setState(State::Armed);
        return;
    }
    case lang::State::Exec:
        if (composite)
            return in.fail(nodePlace(m_node)
                           + "a composite action runs its body: write "
                             "(seq BODY (act ActComp "
                           + m_path + " final))");
        setState(State::Exec);
        if (in.recovery)
            m_machine.emit(Signal::qact(m_path, "start", m_params));
        return;
    case lang::State::Trap: {
        restoreTrapCause(in);
        setState(State::Trap);
        if (in.recovery)
            alarm(m_trapped == Trapped::ByStop ? "interrupt" : "pre", m_trapReason);
        return;
    }
    case lang::State::Final:
        if (!m_runningBody || !composite || !m_class->body)
            return in.fail(nodePlace(m_node)
                           + "a final action stands only as "
                             "(seq BODY (act ActComp a final)), a composite "
                             "whose body runs");
        restoreBody(in);
        return;
    default:
        return in.fail(nodePlace(m_node) + "an action cannot be in state "
                       + lang::stateName(m_node.state));
    }
}

void ActRunner::restoreBody(CheckpointIn &in) {
    // The body's residual term already names its actions by path and carries the
    // original ids; a composite started inside it prefixes as usual.
    Frame body = bodyFrame();
    body.idPrefix.clear();
    body.namesArePaths = true;
    m_body = residualRunner(m_machine, *m_runningBody, body, this, childKey(0));
    setState(State::Body);
    m_body->restore(in);
}

} // namespace yalta::exec::detail
