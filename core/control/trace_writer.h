#pragma once

#include "exec/interpreter.h"

#include <nlohmann/json.hpp>
#include <ostream>
#include <string>
#include <vector>

namespace yalta::control {

// Signals in their JSON form (semantics.md §2): ["Qact", "a", "pre", {"who": "left"}].
nlohmann::ordered_json signalJson(const exec::Signal &signal);

// Writes the JSON Lines trace of cli.md §3, one object a line, flushed line by line so
// that a run that stops keeps its trace so far.
class TraceWriter {
public:
    explicit TraceWriter(std::ostream &out)
        : m_out(out) {}

    void reaction(long long step,
                  double time,
                  const std::vector<exec::Signal> &inputs,
                  const exec::Reaction &reaction);
    void end(const std::string &outcome,
             long long step,
             double time,
             const std::vector<exec::Waiting> &waiting,
             std::size_t undelivered);

private:
    void line(const nlohmann::ordered_json &object);

    std::ostream &m_out;
};

} // namespace yalta::control
