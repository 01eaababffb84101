#include "robot/alarm_forwarder.h"

#include "expr/value.h"
#include "robot/robot_link.h"

namespace yalta::robot {

void AlarmForwarder::reaction(long long step,
                              double time,
                              const std::vector<exec::Signal> &inputs,
                              const exec::Reaction &reaction) {
    m_next.reaction(step, time, inputs, reaction);
}

void AlarmForwarder::backupReaction(const std::string &backup,
                                    long long step,
                                    double time,
                                    const std::vector<exec::Signal> &inputs,
                                    const exec::Reaction &reaction) {
    m_next.backupReaction(backup, step, time, inputs, reaction);
}

void AlarmForwarder::kbChanged(const kb::Change &change) {
    m_next.kbChanged(change);
}

void AlarmForwarder::ruleFired(const kb::RuleFiring &firing) {
    m_next.ruleFired(firing);
}

void AlarmForwarder::robot(double time,
                           const std::string &action,
                           const std::string &what,
                           const std::string &reason) {
    m_next.robot(time, action, what, reason);
}

void AlarmForwarder::alarm(double time,
                           const std::string &action,
                           const std::string &cause,
                           const std::string &reason) {
    m_next.alarm(time, action, cause, reason);
    m_link.publishAlarm(expr::numberText(time) + " " + cause + " " + action + ": " + reason);
}

void AlarmForwarder::operatorInput(double time, const exec::Signal &input) {
    m_next.operatorInput(time, input);
}

void AlarmForwarder::operatorEdit(double time, const std::string &what) {
    m_next.operatorEdit(time, what);
}

} // namespace yalta::robot
