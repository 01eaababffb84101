#pragma once

#include "exec/signal.h"
#include "util/result.h"

#include <optional>
#include <string>
#include <vector>

namespace yalta::script {

// FNV-1a of a text, 16 hex digits.
std::string textHash(const std::string &text);

// One argument of a pattern or of a signal to send, as written.
struct ScriptArg {
    enum class Kind { Any, Literal, Match }; // *, a literal, $N
    Kind kind = Kind::Literal;
    std::string text; // the literal's text (a string without its quotes)
    bool quoted = false;
    int match = 0; // $N
    int line = 0;
    int column = 0;
};

struct ScriptSignal {
    exec::SignalKind kind = exec::SignalKind::Ract;
    std::vector<ScriptArg> args;
    int line = 0;
    int column = 0;
};

// `on PATTERN [after S] send SIGNAL, ... [times N]` or `at S send SIGNAL, ...`.
struct ScriptRule {
    bool isAt = false;
    ScriptSignal pattern; // on: an output signal with literal or * arguments
    double delay = 0.0;   // on: after S; at: the time
    std::vector<ScriptSignal> send;
    std::optional<int> times;
    int line = 0;
};

// An environment script (cli.md §2), parsed: one rule a line, `#` comments.
struct EnvironmentScript {
    std::vector<ScriptRule> rules;
    // FNV-1a of the file's text, in hex: a checkpoint resumes exactly only with the
    // script it was written with (semantics.md §8).
    std::string hash = textHash("");
};

// "LINE:COL: message" on a malformed line.
Result<EnvironmentScript> parseEnvironmentScript(const std::string &text);

// Whether output matches pattern: same name; each pattern argument * or the same text as
// the output's argument there (7 matches 7 and "7"); arguments past the pattern's free.
bool matches(const ScriptSignal &pattern, const exec::Signal &output);
// The same, given the output's argument texts (exec::argumentTexts), its kind already
// the pattern's.
bool matches(const ScriptSignal &pattern, const std::vector<std::string> &outputArgs);

// The input signal a rule sends for the output it matched ($N replaced by the output's
// N-th argument); an error "LINE:COL: ..." if $N is past the output's last argument.
Result<exec::Signal> instantiate(const ScriptSignal &signal, const exec::Signal &matched);
// The same, given the matched signal's argument texts.
Result<exec::Signal> instantiate(const ScriptSignal &signal,
                                 const exec::Signal &matched,
                                 const std::vector<std::string> &matchedArgs);

} // namespace yalta::script
