#include "robot/robot_run.h"

#include "control/controller.h"
#include "robot/alarm_publisher.h"
#include "robot/robot_driver.h"
#include "robot/robot_link.h"
#include "robot/robot_sensors.h"

#include <QCoreApplication>
#include <QEventLoop>
#include <QTimer>

namespace yalta::robot {

RobotRunResult runOnRobot(std::shared_ptr<lang::Program> program,
                          kb::WorldFile file,
                          const BridgeFile &bridge,
                          const std::string &url,
                          script::ScriptedEnvironment *script,
                          const control::RunLimits &limits,
                          control::TraceWriter &trace) {
    static int argc = 1;
    static char name[] = "yalta";
    static char *argv[] = {name, nullptr};
    std::unique_ptr<QCoreApplication> app;
    if (!QCoreApplication::instance())
        app = std::make_unique<QCoreApplication>(argc, argv);

    RobotRunResult result;
    kb::KnowledgeBase kb = std::move(file.kb);
    RobotSensors sensors(kb); // min_clearance over the positions the topics write
    RobotLink link(bridge, kb, QUrl(QString::fromStdString(url)));

    // The run starts once the robot is reached, or not at all: never a silent hang.
    {
        QEventLoop wait;
        QTimer timeout;
        timeout.setSingleShot(true);
        QObject::connect(&timeout, &QTimer::timeout, &wait, &QEventLoop::quit);
        QObject::connect(&link, &RobotLink::linkChanged, &wait, [&](bool up) {
            if (up)
                wait.quit();
        });
        link.open();
        timeout.start(static_cast<int>(bridge.connectTimeout * 1000));
        wait.exec();
        if (!link.isConnected()) {
            link.close();
            result.linkError = "cannot reach the robot at " + url + " (within "
                               + expr::numberText(bridge.connectTimeout) + " s)";
            return result;
        }
    }
    link.startClock();
    control::Controller controller(std::move(program), kb, link, script, trace,
                                   control::Controller::Options{});
    AlarmPublisher publisher(link);
    Subscription publishing = controller.observe(publisher);
    RobotDriver driver(controller, link, limits);
    result.run = driver.run(trace, script);
    link.close();
    return result;
}

} // namespace yalta::robot
