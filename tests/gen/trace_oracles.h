#pragma once

#include "generated_case.h"

#include <map>
#include <optional>
#include <string>
#include <vector>

namespace yalta::gen {

// Every line of a trace is valid per cli.md §3: a JSON object of a known kind with its
// fields, reactions numbered on from the first, times that never go back, signals in
// their JSON form, each ignored input with a reason, and one end line, last, whose step
// and time are the last reaction's. For a scripted run, the end line's `undelivered` is
// what the script scheduled and no reaction delivered.
std::optional<std::string> checkTraceShape(const GeneratedCase &c, const std::string &trace);

// The protocol (semantics.md §3, §5, §10): no Qact(a, start) for an atomic action already
// started and not yet ended, stopped or trapped; each launched continuous action gets one
// Qact(a, end) while launched (γ is a set), and all of them by the time a run completes;
// an input with more arguments than its signal takes is ignored; data references are read
// afresh before every signal that carries the parameters, which are the class's; no
// `late` alarm for an action not running; no trap as "already running" (semantics.md
// §10). The first fault of each, by name ("protocol:start", "protocol:gamma", ...).
std::map<std::string, std::string> checkProtocol(const GeneratedCase &c, const std::string &trace);

// The atomic actions' starts, in order: for comparing with `simulate`.
std::vector<std::string> atomicStarts(const GeneratedCase &c, const std::string &trace);

// The reactions of a trace as (inputs consumed, outputs + internal) counts: a reaction
// whose inputs were all consumed (none ignored) yet emitted nothing, by step.
std::vector<long long> silentReactions(const std::string &trace);

} // namespace yalta::gen
