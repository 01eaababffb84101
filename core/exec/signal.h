#pragma once

#include "expr/value.h"

#include <optional>
#include <string>
#include <vector>

namespace yalta::exec {

enum class SignalKind {
    // outputs, plan -> environment (semantics.md §2)
    Qact,
    Qalarm,
    Qcond,
    Qevent,
    Qalt,
    Qval,
    // the controller's, not the plan's (control.md §4): a `semi` start asks the operator
    Qconfirm,
    // inputs, environment -> plan
    Ract,
    Rcond,
    Revent,
    Ralt,
    Rval,
    // the operator's answer to Qconfirm, taken by the controller
    Rconfirm,
};

// One signal of semantics.md §2. `subject` is what it is about (an action's instance
// path, a condition, an event, an alternative's number, a data path); `word` the verb
// (pre, start, effet, end, back / ok, nok, stop, redo, terminate, again / interrupt,
// late). The JSON form is ["Name", subject, word, params | reason...].
struct Signal {
    SignalKind kind = SignalKind::Qact;
    std::string subject;
    std::string word;
    std::optional<expr::Params> params;
    std::optional<std::string> reason;
    long long branch = 0; // Ralt: the branch chosen, from 1
    expr::Value value;    // Rval

    bool operator==(const Signal &) const = default;

    static Signal
    qact(std::string action, std::string word, std::optional<expr::Params> params = {});
    static Signal
    ract(std::string action, std::string word, std::optional<std::string> reason = {});
};

const char *signalName(SignalKind kind);
std::optional<SignalKind> signalKindFromName(const std::string &name);
bool isOutput(SignalKind kind);

// The arguments as text, for matching script patterns (cli.md §2) and for $1..$9: the
// subject, the word or branch or value, then params (as {k: v}) and the reason.
std::vector<std::string> argumentTexts(const Signal &signal);
// The same into texts kept from one signal to the next, whose room is reused.
void argumentTexts(const Signal &signal, std::vector<std::string> &into);
// "Qact(a, pre, {who: left})", for messages.
std::string toText(const Signal &signal);

} // namespace yalta::exec
