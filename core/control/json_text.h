#pragma once

#include "exec/signal.h"

#include <string>

namespace yalta::control {

// Appends JSON text for the trace by hand: the trace writes one line per reaction, and
// building a JSON object tree for each costs more than the interpreter's reaction.
void appendJsonString(std::string &out, const std::string &text);
void appendJsonNumber(std::string &out, double number);
void appendJsonValue(std::string &out, const expr::Value &value);
// A signal in its JSON form (semantics.md §2): ["Qact","a","pre",{"who":"left"}].
void appendJsonSignal(std::string &out, const exec::Signal &signal);

} // namespace yalta::control
