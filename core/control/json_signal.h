#pragma once

#include "exec/signal.h"
#include "util/result.h"

#include <nlohmann/json.hpp>

namespace yalta::control {

// A signal read back from its JSON form (semantics.md §2, as appendJsonSignal writes it):
// ["Name", subject, word | branch | value, {params}, reason]. The error says which part
// is wrong, for a trace line's message.
Result<exec::Signal> signalFromJson(const nlohmann::ordered_json &json);

} // namespace yalta::control
