#include "respond/plan_responder.h"

#include "kb/action_instance.h"

namespace yalta::respond {

using exec::Signal;
using exec::SignalKind;

namespace {

kb::ActionInstance instanceOf(const Signal &query, const lang::ClassDecl &cls) {
    return {query.subject, cls.name.text, query.params.value_or(expr::Params{})};
}

} // namespace

PlanResponder::PlanResponder(kb::KnowledgeBase &kb, kb::InferenceEngine &inference)
    : m_kb(kb)
    , m_inference(inference) {}

Signal PlanResponder::replied(const Signal &query, Signal reply) const {
    if (m_observer)
        m_observer->answered(query, reply);
    return reply;
}

Signal PlanResponder::value(const Signal &query, std::string &problem) {
    Result<expr::Value> value = m_kb.acquire(query.subject);
    Signal reply;
    reply.kind = SignalKind::Rval;
    reply.subject = query.subject;
    if (value)
        reply.value = value.value();
    else
        problem = value.error();
    return replied(query, std::move(reply));
}

Signal PlanResponder::condition(const Signal &query, std::string &problem) {
    Result<bool> holds =
        m_inference.checkCondition(query.subject, query.params.value_or(expr::Params{}));
    Signal reply;
    reply.kind = SignalKind::Rcond;
    reply.subject = query.subject;
    reply.word = holds && holds.value() ? "ok" : "nok";
    if (!holds)
        problem = "condition " + query.subject + ": " + holds.error();
    return replied(query, std::move(reply));
}

Signal PlanResponder::preconditions(const Signal &query, const lang::ClassDecl *cls) {
    if (!cls)
        return replied(query, Signal::ract(query.subject, "nok",
                                           "no class is known for '" + query.subject + "'"));
    Status holds = m_inference.checkPreconditions(instanceOf(query, *cls));
    return replied(query, holds ? Signal::ract(query.subject, "ok")
                                : Signal::ract(query.subject, "nok", holds.error()));
}

std::vector<kb::ControlRequest> PlanResponder::effects(const Signal &query,
                                                       const lang::ClassDecl &cls) {
    std::vector<kb::ControlRequest> requests = m_inference.applyEffects(instanceOf(query, cls));
    if (cls.kind != lang::ClassKind::Continuous)
        m_inference.deactivate(query.subject);
    if (m_observer)
        m_observer->applied(query);
    return requests;
}

} // namespace yalta::respond
