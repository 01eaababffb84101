// Run mode on a robot (issue 16): Run ▸ Environment remembered in the settings, a run on
// the test rosbridge server's two-arm robot through RunSession, the connection indicator
// in the run tool bar, and the KB (the world view's source) fed from the robot's topics.
#include "app/studio/main_window.h"
#include "lang/analysis.h"
#include "monitor/robot_indicator.h"
#include "monitor/run_environment.h"
#include "monitor/run_environment_dialog.h"
#include "monitor/run_mode.h"
#include "monitor/run_session.h"
#include "monitor/run_tool_bar.h"
#include "robot/robot_link.h"
#include "rosbridge_test_server.h"
#include "util/files.h"

#include <QAction>
#include <QApplication>
#include <QLineEdit>
#include <QRadioButton>
#include <QTemporaryDir>
#include <QTest>
#include <QTimer>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

namespace yalta::monitor {
namespace {

using robot::test::RosbridgeTestServer;

const std::string kSource = YALTA_SOURCE_DIR;
const QString kOrganization = QStringLiteral("YALTA");
const QString kApplication = QStringLiteral("YALTA Studio");

std::shared_ptr<lang::Program> connecteurs() {
    Result<std::string> text = readFile(kSource + "/plans/connecteurs.yalta");
    return std::make_shared<lang::Program>(lang::analyze(text.value()).program);
}

TEST(RunEnvironment, TheChoiceIsRememberedAndTheDialogEditsIt) {
    RunEnvironment e;
    e.kind = RunEnvironment::Kind::Robot;
    e.robotUrl = QStringLiteral("ws://cell:9090");
    e.bridgeFile = QStringLiteral("/tmp/b.bridge.json");
    e.save(kOrganization, kApplication);
    RunEnvironment back = RunEnvironment::load(kOrganization, kApplication);
    EXPECT_EQ(back.kind, RunEnvironment::Kind::Robot);
    EXPECT_EQ(back.robotUrl, e.robotUrl);
    EXPECT_EQ(back.bridgeFile, e.bridgeFile);
    EXPECT_EQ(back.summary(), QStringLiteral("the robot at ws://cell:9090 (b.bridge.json)"));

    RunEnvironmentDialog dialog(back);
    EXPECT_TRUE(dialog.findChild<QRadioButton *>(QStringLiteral("robotChoice"))->isChecked());
    dialog.findChild<QLineEdit *>(QStringLiteral("robotUrl"))->setText("ws://other:9090");
    EXPECT_EQ(dialog.environment().robotUrl, QStringLiteral("ws://other:9090"));
    RunEnvironment world;
    world.save(kOrganization, kApplication); // the other tests start from the default
}

TEST(RobotRunSession, TheConnecteursPlanRunsOnTheRobotWithTheIndicator) {
    RosbridgeTestServer server;
    server.setDefault({RosbridgeTestServer::Play::Succeed, 10, ""});
    Result<std::unique_ptr<RunSession>> made = RunSession::createOnRobot(
        connecteurs(), "", server.url(), kSource + "/plans/connecteurs.bridge.json");
    ASSERT_TRUE(made) << made.error();
    RunSession &session = *made.value();
    ASSERT_NE(session.robotLink(), nullptr);
    RobotIndicator indicator(*session.robotLink());
    EXPECT_TRUE(indicator.text().contains("connecting"));
    ASSERT_TRUE(QTest::qWaitFor([&] { return session.robotLink()->isConnected(); }, 3000));
    EXPECT_TRUE(indicator.text().contains("robot connected"));
    session.clock().play();
    ASSERT_TRUE(QTest::qWaitFor([&] { return session.completed(); }, 5000))
        << session.stateText().toStdString();
    // The pose topic moved the arm in the KB, which the world view draws.
    EXPECT_EQ(session.kb().read("bras1.position"), expr::Value(expr::Vec3{0.4, 0.0, 0.3}));
    EXPECT_FALSE(session.teleoperation().jog("bras1", 0.1, 0, 0).ok()); // the robot's own controls
    server.dropClients();
    EXPECT_TRUE(QTest::qWaitFor([&] { return indicator.text().contains("link lost"); }, 3000));
}

// As `yalta run --robot` does, a run the studio drives on the robot publishes its alarms
// on the bridge's alarm topic: an aborted goal traps its action, and the cell hears it.
TEST(RobotRunSession, ItsAlarmsGoOutOnTheBridgesAlarmTopic) {
    RosbridgeTestServer server;
    server.setDefault({RosbridgeTestServer::Play::Abort, 10, "gripper jammed"});
    Result<std::string> bridge = readFile(kSource + "/plans/connecteurs.bridge.json");
    ASSERT_TRUE(bridge) << bridge.error();
    nlohmann::json patched = nlohmann::json::parse(bridge.value());
    patched["alarm_topic"] = "/yalta/alarms";
    QTemporaryDir dir;
    const std::string bridgePath = dir.filePath("b.bridge.json").toStdString();
    ASSERT_TRUE(writeFileAtomically(bridgePath, patched.dump()));
    Result<std::unique_ptr<RunSession>> made =
        RunSession::createOnRobot(connecteurs(), "", server.url(), bridgePath);
    ASSERT_TRUE(made) << made.error();
    RunSession &session = *made.value();
    ASSERT_TRUE(QTest::qWaitFor([&] { return session.robotLink()->isConnected(); }, 3000));
    session.clock().play();
    auto published = [&server] {
        for (const nlohmann::json &p : server.received("publish"))
            if (p.value("topic", "") == "/yalta/alarms")
                return true;
        return false;
    };
    ASSERT_TRUE(QTest::qWaitFor(published, 5000)) << session.stateText().toStdString();
    ASSERT_FALSE(server.received("advertise").empty());
    EXPECT_EQ(server.received("advertise")[0]["topic"], "/yalta/alarms");
}

TEST(RobotRunSession, ABadBridgeFileIsRefusedWithItsPointer) {
    Result<std::unique_ptr<RunSession>> made =
        RunSession::createOnRobot(connecteurs(), "", "ws://127.0.0.1:1", kSource + "/README.md");
    ASSERT_FALSE(made);
    EXPECT_EQ(made.error(), kSource + "/README.md: error: /: not JSON");
}

TEST(RobotRunMode, StartRunModeRunsOnTheChosenRobot) {
    RosbridgeTestServer server;
    server.setDefault({RosbridgeTestServer::Play::Succeed, 10, ""});
    RunEnvironment e;
    e.kind = RunEnvironment::Kind::Robot;
    e.robotUrl = QString::fromStdString(server.url());
    e.bridgeFile = QString::fromStdString(kSource + "/plans/connecteurs.bridge.json");
    e.save(kOrganization, kApplication);
    studio::MainWindow window;
    ASSERT_TRUE(window.openFile(QString::fromStdString(kSource + "/plans/connecteurs.yalta")).ok());
    // A failure would open a message box: closed at once, so that the test fails, not hangs.
    QTimer guard;
    QObject::connect(&guard, &QTimer::timeout, [] {
        if (QWidget *modal = QApplication::activeModalWidget())
            modal->close();
    });
    guard.start(100);
    window.findChild<QAction *>(QStringLiteral("startRunAction"))->trigger();
    ASSERT_NE(window.runMode(), nullptr);
    RunSession *session = window.runMode()->session();
    ASSERT_NE(session->robotLink(), nullptr);
    RobotIndicator *indicator = window.runMode()->toolBar()->findChild<RobotIndicator *>();
    ASSERT_NE(indicator, nullptr);
    ASSERT_TRUE(QTest::qWaitFor([&] { return session->robotLink()->isConnected(); }, 3000));
    session->clock().play();
    EXPECT_TRUE(QTest::qWaitFor([&] { return session->completed(); }, 5000));
    EXPECT_FALSE(server.received("send_action_goal").empty());
    RunEnvironment world;
    world.save(kOrganization, kApplication);
}

} // namespace
} // namespace yalta::monitor
