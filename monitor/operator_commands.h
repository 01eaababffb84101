#pragma once

#include <QObject>
#include <set>
#include <string>

namespace yalta::control {
class Controller;
}

namespace yalta::exec {
struct Signal;
}

namespace yalta::monitor {

// The operator's answers to a run (control.md §4, gui.md §3): a branch of a pending
// alternative, an event, redo, back, terminate, stop or end of an action, a confirmation,
// interrupt all and resume. Answers are queued to the controller and delivered at the
// next reaction. It also keeps what the robot reported of each action (halted, manual),
// which decides what the operator panel offers. RunSession owns it and feeds it the
// robot's reports; the controller must outlive it. It emits stateChanged() after every
// command: the run can move again.
class OperatorCommands : public QObject {
    Q_OBJECT

public:
    explicit OperatorCommands(control::Controller &controller, QObject *parent = nullptr);

    void chooseBranch(const std::string &alternative, long long branch);
    void sendEvent(const std::string &event);
    void actOn(const std::string &action, const std::string &word); // redo back terminate stop end
    void confirm(const std::string &action);
    void interruptAll();
    void resumeAll();

    // What the robot reported of an action (ControllerObserver::robot()).
    void robotReported(const std::string &action, const std::string &what);
    // It was halted on the robot (a stop, an interruption), where back resumes it; it runs
    // in manual mode.
    bool halted(const std::string &action) const { return m_halted.count(action) > 0; }
    bool manual(const std::string &action) const { return m_manual.count(action) > 0; }

signals:
    void stateChanged();

private:
    void queue(exec::Signal signal);

    control::Controller &m_controller;
    std::set<std::string> m_halted;
    std::set<std::string> m_manual;
};

} // namespace yalta::monitor
