#pragma once

#include "control/controller_observer.h"
#include "exec/interpreter.h"

#include <ostream>
#include <string>
#include <vector>

namespace yalta::control {

// Writes the JSON Lines trace of cli.md §3, one object a line, through the stream's
// buffer (a line per reaction flushed one by one cost more than the run); the end line
// flushes, and a run that stops on a script error flushes what it has written.
// With the embedded environment it also writes the controller's events (control.md §6):
// `kb`, `rule`, `robot`, `alarm` and `operator` lines, each with its time.
class TraceWriter : public ControllerObserver {
public:
    explicit TraceWriter(std::ostream &out)
        : m_out(out) {}

    void reaction(long long step,
                  double time,
                  const std::vector<exec::Signal> &inputs,
                  const exec::Reaction &reaction) override;
    // A backup plan's reaction line carries "plan": its name after the step.
    void backupReaction(const std::string &backup,
                        long long step,
                        double time,
                        const std::vector<exec::Signal> &inputs,
                        const exec::Reaction &reaction) override;
    void kbChanged(const kb::Change &change) override;
    void ruleFired(const kb::RuleFiring &firing) override;
    void robot(double time,
               const std::string &action,
               const std::string &what,
               const std::string &reason) override;
    void alarm(double time,
               const std::string &action,
               const std::string &cause,
               const std::string &reason) override;
    void operatorInput(double time, const exec::Signal &input) override;
    void operatorEdit(double time, const std::string &what) override;
    void end(const std::string &outcome,
             long long step,
             double time,
             const std::vector<exec::Waiting> &waiting,
             std::size_t undelivered);
    void flush() { m_out.flush(); }

private:
    void writeReaction(const std::string *backup,
                       long long step,
                       double time,
                       const std::vector<exec::Signal> &inputs,
                       const exec::Reaction &reaction);
    void flushLine();
    void startEvent(const char *kind, double time);
    void field(const char *key, const std::string &text);

    std::ostream &m_out;
    std::string m_line;
};

} // namespace yalta::control
