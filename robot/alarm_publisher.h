#pragma once

#include "control/controller_observer.h"

namespace yalta::robot {

class RobotLink;

// Publishes the controller's alarms on the robot's side (RobotLink::publishAlarm): a
// dashboard in the cell sees what the operator sees. One observer among the controller's
// (Controller::observe); it hears nothing else.
class AlarmPublisher : public control::ControllerObserver {
public:
    explicit AlarmPublisher(RobotLink &link)
        : m_link(link) {}

    void reaction(long long,
                  double,
                  const std::vector<exec::Signal> &,
                  const exec::Reaction &) override {}
    void alarm(double time,
               const std::string &action,
               const std::string &cause,
               const std::string &reason) override;

private:
    RobotLink &m_link;
};

} // namespace yalta::robot
