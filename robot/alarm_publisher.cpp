#include "robot/alarm_publisher.h"

#include "expr/value.h"
#include "robot/robot_link.h"

namespace yalta::robot {

void AlarmPublisher::alarm(double time,
                           const std::string &action,
                           const std::string &cause,
                           const std::string &reason) {
    m_link.publishAlarm(expr::numberText(time) + " " + cause + " " + action + ": " + reason);
}

} // namespace yalta::robot
