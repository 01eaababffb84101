#pragma once

#include "control/controller.h"
#include "control/scripted_run.h"

#include <QEventLoop>
#include <QObject>
#include <QTimer>

namespace yalta::robot {

class RobotLink;

// Drives a controller over a real robot from the Qt event loop: it advances the
// controller as far as the robot's clock allows, then sleeps in the loop until the robot
// says something (RobotLink::arrived) or the next deadline comes (a tick, an alarm, the
// script's next line). The CLI's runEmbedded loop, made event-driven.
class RobotDriver : public QObject {
    Q_OBJECT

public:
    RobotDriver(control::Controller &controller,
                RobotLink &link,
                const control::RunLimits &limits,
                QObject *parent = nullptr);

    // Runs until the plan completes, stalls or hits a limit; writes the trace's end line.
    control::RunResult run(control::TraceWriter &trace, script::ScriptedEnvironment *script);

private:
    void step();
    void wake();
    void finish(control::Outcome outcome);

    control::Controller &m_controller;
    RobotLink &m_link;
    control::RunLimits m_limits;
    QEventLoop m_loop;
    QTimer m_timer;
    bool m_wakeQueued = false;
    bool m_done = false;
    control::Outcome m_outcome = control::Outcome::Completed;
};

} // namespace yalta::robot
