#pragma once

#include "kb/inference_engine.h"
#include "kb/knowledge_base.h"
#include "lang/program.h"
#include "respond/responder_observer.h"

#include <string>
#include <vector>

namespace yalta::respond {

// The knowledge base's and the inference engine's answers to the interpreter's queries
// (control.md §1-§2), written once: `Qval` read from the KB, `Qcond` evaluated, `Qact(a,
// pre)` checked against a's class (the first failing precondition is the reason) and
// `Qact(a, effet)` applied. The execution controller uses it beside the robot and the
// simulator with its symbolic durations, so that `run` and `simulate` answer alike. It
// holds references to the KB and the engine its owner keeps.
class PlanResponder {
public:
    PlanResponder(kb::KnowledgeBase &kb, kb::InferenceEngine &inference);

    void setObserver(ResponderObserver *observer) { m_observer = observer; }

    // Rval(path, value); a path the KB cannot read is answered null, `problem` says why.
    exec::Signal value(const exec::Signal &query, std::string &problem);
    // Rcond(c, ok|nok); a condition that cannot be evaluated is nok, `problem` says why.
    exec::Signal condition(const exec::Signal &query, std::string &problem);
    // Ract(a, ok) or Ract(a, nok, reason); with no class known for a, nok with that reason.
    exec::Signal preconditions(const exec::Signal &query, const lang::ClassDecl *cls);
    // Applies a's effects in order; a non-continuous action is over, so its rules are no
    // longer active. Returns what the effects ask of the controller.
    std::vector<kb::ControlRequest> effects(const exec::Signal &query, const lang::ClassDecl &cls);

private:
    exec::Signal replied(const exec::Signal &query, exec::Signal reply) const;

    kb::KnowledgeBase &m_kb;
    kb::InferenceEngine &m_inference;
    ResponderObserver *m_observer = nullptr;
};

} // namespace yalta::respond
