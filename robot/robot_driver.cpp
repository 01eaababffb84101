#include "robot/robot_driver.h"

#include "robot/robot_link.h"

#include <cmath>

namespace yalta::robot {

RobotDriver::RobotDriver(control::Controller &controller,
                         RobotLink &link,
                         const control::RunLimits &limits,
                         QObject *parent)
    : QObject(parent)
    , m_controller(controller)
    , m_link(link)
    , m_limits(limits) {
    m_timer.setSingleShot(true);
    m_timer.setTimerType(Qt::PreciseTimer);
    connect(&m_timer, &QTimer::timeout, this, &RobotDriver::step);
    connect(&m_link, &RobotLink::arrived, this, &RobotDriver::wake);
}

void RobotDriver::wake() {
    // Many messages in a row make one step, after them, from the loop (not from inside
    // the socket's signal).
    if (m_wakeQueued || m_done)
        return;
    m_wakeQueued = true;
    QMetaObject::invokeMethod(this, &RobotDriver::step, Qt::QueuedConnection);
}

void RobotDriver::finish(control::Outcome outcome) {
    m_done = true;
    m_outcome = outcome;
    m_timer.stop();
    m_loop.quit();
}

void RobotDriver::step() {
    m_wakeQueued = false;
    if (m_done)
        return;
    for (;;) {
        if (m_controller.completed())
            return finish(control::Outcome::Completed);
        if (m_controller.step() >= m_limits.maxSteps)
            return finish(control::Outcome::Limit);
        std::optional<double> next = m_controller.nextTime();
        double now = m_link.clock().value_or(0.0);
        if (!next && !m_link.pending())
            return finish(m_controller.interpreter().deadlocked() ? control::Outcome::Deadlock
                                                                  : control::Outcome::Stalled);
        if (next && m_limits.maxTime && *next > *m_limits.maxTime && !m_link.pending())
            return finish(control::Outcome::Limit);
        if (m_link.pending() || (next && *next <= now)) {
            m_controller.advance();
            if (m_controller.error())
                return finish(control::Outcome::ScriptError);
            continue;
        }
        // Until the next deadline on robot time, or until the robot says something.
        m_timer.start(static_cast<int>(std::ceil((*next - now) * 1000)));
        return;
    }
}

control::RunResult RobotDriver::run(control::TraceWriter &trace,
                                    script::ScriptedEnvironment *script) {
    QMetaObject::invokeMethod(this, &RobotDriver::step, Qt::QueuedConnection);
    m_loop.exec();
    control::RunResult result;
    result.outcome = m_outcome;
    result.step = m_controller.step();
    result.time = m_controller.lastReactionTime();
    if (m_outcome == control::Outcome::ScriptError) {
        result.error = *m_controller.error();
        trace.flush();
        return result;
    }
    trace.end(control::outcomeName(m_outcome), result.step, result.time, m_controller.waiting(),
              script ? script->undelivered() : 0);
    return result;
}

} // namespace yalta::robot
