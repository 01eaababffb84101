#pragma once

#include "control/controller_observer.h"

namespace yalta::robot {

class RobotLink;

// Passes everything the controller does on to the trace (or any observer), and its
// alarms to the robot's side too (RobotLink::publishAlarm): a dashboard in the cell sees
// what the operator sees.
class AlarmForwarder : public control::ControllerObserver {
public:
    AlarmForwarder(control::ControllerObserver &next, RobotLink &link)
        : m_next(next)
        , m_link(link) {}

    void reaction(long long step,
                  double time,
                  const std::vector<exec::Signal> &inputs,
                  const exec::Reaction &reaction) override;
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

private:
    control::ControllerObserver &m_next;
    RobotLink &m_link;
};

} // namespace yalta::robot
