#pragma once

#include "exec/interpreter.h"

#include <ostream>
#include <string>
#include <vector>

namespace yalta::control {

// Writes the JSON Lines trace of cli.md §3, one object a line, through the stream's
// buffer (a line per reaction flushed one by one cost more than the run); the end line
// flushes, and a run that stops on a script error flushes what it has written.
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
    void flush() { m_out.flush(); }

private:
    void flushLine();

    std::ostream &m_out;
    std::string m_line;
};

} // namespace yalta::control
