// The robot link against the test rosbridge server: each mapping (action, service,
// topic, local wait) and each fault (abort, goal rejected, no answer, connection lost,
// malformed messages): a clear trap or alarm, never a crash nor a hang.
#include "robot/robot_link.h"
#include "robot_test_support.h"
#include "rosbridge_test_server.h"

#include <QSignalSpy>
#include <gtest/gtest.h>

namespace yalta::robot {
namespace {

using nlohmann::json;
using test::RosbridgeTestServer;
using world::WorldEvent;
using world::WorldEventKind;

class RobotLinkTest : public ::testing::Test {
protected:
    void SetUp() override {
        m_world = test::defaultWorld();
        m_bridge = test::exampleBridge();
    }

    RobotLink &connect() {
        m_link = std::make_unique<RobotLink>(m_bridge, m_world.kb,
                                             QUrl(QString::fromStdString(m_server.url())));
        m_link->open();
        EXPECT_TRUE(test::waitUntil([&] { return m_link->isConnected(); }));
        m_link->startClock();
        return *m_link;
    }

    // Waits for the first event of `kind` about `action`; the others are kept in m_seen.
    std::optional<WorldEvent>
    waitFor(WorldEventKind kind, const std::string &action, int timeoutMs = 3000) {
        std::optional<WorldEvent> found;
        test::waitUntil(
            [&] {
                for (const WorldEvent &e : m_link->poll()) {
                    m_seen.push_back(e);
                    if (!found && e.kind == kind && e.action == action)
                        found = e;
                }
                return found.has_value();
            },
            timeoutMs);
        return found;
    }

    RosbridgeTestServer m_server;
    kb::WorldFile m_world;
    BridgeFile m_bridge;
    std::unique_ptr<RobotLink> m_link;
    std::vector<WorldEvent> m_seen;
};

TEST_F(RobotLinkTest, AMoveSendsItsGoalAndEndsOnSucceeded) {
    RobotLink &link = connect();
    EXPECT_TRUE(link.start(test::moveCall("go", "bras1", {0.4, 0.0, 0.3})).empty());
    EXPECT_TRUE(link.isRunning("go"));
    ASSERT_TRUE(test::waitUntil([&] { return !m_server.received("send_action_goal").empty(); }));
    json goal = m_server.received("send_action_goal").front();
    EXPECT_EQ(goal["action"], "/bras1/move_to");
    EXPECT_EQ(goal["action_type"], "yalta_cell_msgs/action/MoveTo");
    EXPECT_EQ(goal["args"]["target"], (json{{"x", 0.4}, {"y", 0.0}, {"z", 0.3}}));
    EXPECT_EQ(goal["args"]["speed"], 0.3);
    EXPECT_TRUE(goal["id"].is_string());
    ASSERT_TRUE(waitFor(WorldEventKind::Ended, "go"));
    EXPECT_FALSE(link.isRunning("go"));
    // The first feedback went to the trace's way too.
    bool feedback = false;
    for (const WorldEvent &e : m_seen)
        feedback = feedback || (e.kind == WorldEventKind::Feedback && e.action == "go");
    EXPECT_TRUE(feedback);
}

TEST_F(RobotLinkTest, TheArmsPoseTopicFeedsTheKnowledgeBase) {
    RobotLink &link = connect();
    ASSERT_TRUE(test::waitUntil([&] { return m_server.received("subscribe").size() == 2; }));
    EXPECT_EQ(m_server.received("subscribe")[0]["topic"], "/bras1/pose");
    EXPECT_EQ(m_server.received("subscribe")[0]["type"], "geometry_msgs/msg/PoseStamped");
    m_server.publish("/bras1/pose",
                     {{"pose", {{"position", {{"x", 0.2}, {"y", 0.1}, {"z", 0.3}}}}}});
    // poll() writes what arrived into the KB.
    EXPECT_TRUE(test::waitUntil([&] {
        link.poll();
        return m_world.kb.read("bras1.position") == expr::Value(expr::Vec3{0.2, 0.1, 0.3});
    }));
    // A message without the field: one alarm, the KB keeps its value.
    m_server.publish("/bras1/pose", {{"header", json::object()}});
    std::optional<WorldEvent> alarm = waitFor(WorldEventKind::Alarm, "");
    ASSERT_TRUE(alarm);
    EXPECT_EQ(alarm->reason, "/bras1/pose: the message has no field 'pose.position'");
    EXPECT_EQ(m_world.kb.read("bras1.position"), expr::Value(expr::Vec3{0.2, 0.1, 0.3}));
}

TEST_F(RobotLinkTest, AnAbortedGoalTrapsWithItsStatusAndText) {
    m_server.setBehaviour("/bras1/move_to", {RosbridgeTestServer::Play::Abort, 10, "collision"});
    RobotLink &link = connect();
    link.start(test::moveCall("go", "bras1", {0.4, 0.0, 0.3}));
    std::optional<WorldEvent> failed = waitFor(WorldEventKind::Failed, "go");
    ASSERT_TRUE(failed);
    EXPECT_EQ(failed->reason, "ABORTED: collision");
}

TEST_F(RobotLinkTest, StopCancelsTheGoalAndBackSendsItAgain) {
    m_server.setBehaviour("/bras1/move_to", {RosbridgeTestServer::Play::Hang, 10, ""});
    RobotLink &link = connect();
    link.start(test::moveCall("go", "bras1", {0.4, 0.0, 0.3}));
    ASSERT_TRUE(waitFor(WorldEventKind::Feedback, "go"));
    link.stop("go");
    ASSERT_TRUE(test::waitUntil([&] { return !m_server.received("cancel_action_goal").empty(); }));
    json cancel = m_server.received("cancel_action_goal").front();
    EXPECT_EQ(cancel["id"], m_server.received("send_action_goal").front()["id"]);
    EXPECT_EQ(cancel["action"], "/bras1/move_to");
    EXPECT_TRUE(link.isRunning("go")); // halted, where back resumes it
    // The CANCELED result of a goal we cancelled is no trap.
    test::waitUntil([&] { return false; }, 50);
    for (const WorldEvent &e : link.poll())
        EXPECT_NE(e.kind, WorldEventKind::Failed) << e.reason;
    link.back("go");
    ASSERT_TRUE(test::waitUntil([&] { return m_server.received("send_action_goal").size() == 2; }));
    EXPECT_NE(m_server.received("send_action_goal")[1]["id"], cancel["id"]);
    link.cancel("go");
    EXPECT_FALSE(link.isRunning("go"));
    ASSERT_TRUE(
        test::waitUntil([&] { return m_server.received("cancel_action_goal").size() == 2; }));
}

TEST_F(RobotLinkTest, ARejectedGoalTraps) {
    m_server.setBehaviour("/bras1/move_to", {RosbridgeTestServer::Play::Reject, 10, ""});
    RobotLink &link = connect();
    link.start(test::moveCall("go", "bras1", {0.4, 0.0, 0.3}));
    std::optional<WorldEvent> failed = waitFor(WorldEventKind::Failed, "go");
    ASSERT_TRUE(failed);
    EXPECT_EQ(failed->reason, "goal rejected: goal rejected by the action server /bras1/move_to");
}

TEST_F(RobotLinkTest, AGoalNotAcceptedInTimeTrapsAndIsCancelled) {
    m_server.setBehaviour("/bras1/move_to", {RosbridgeTestServer::Play::Silent, 10, ""});
    m_bridge.primitives["move"].acceptTimeout = 0.05;
    RobotLink &link = connect();
    link.start(test::moveCall("go", "bras1", {0.4, 0.0, 0.3}));
    std::optional<WorldEvent> failed = waitFor(WorldEventKind::Failed, "go");
    ASSERT_TRUE(failed);
    EXPECT_EQ(failed->reason, "goal not accepted within 0.05 s");
    ASSERT_TRUE(test::waitUntil([&] { return !m_server.received("cancel_action_goal").empty(); }));
}

TEST_F(RobotLinkTest, ALostConnectionTrapsTheRunningActionsAndReconnects) {
    m_server.setBehaviour("/bras1/move_to", {RosbridgeTestServer::Play::Close, 20, ""});
    m_server.setBehaviour("/bras2/move_to", {RosbridgeTestServer::Play::Hang, 20, ""});
    m_bridge.reconnectInitial = 0.02;
    RobotLink &link = connect();
    QSignalSpy changes(&link, &RobotLink::linkChanged);
    link.start(test::moveCall("one", "bras1", {0.4, 0.0, 0.3}));
    link.start(test::moveCall("two", "bras2", {0.4, 0.1, 0.3}));
    std::optional<WorldEvent> one = waitFor(WorldEventKind::Failed, "one");
    ASSERT_TRUE(one);
    EXPECT_EQ(one->reason, "robot link lost");
    bool two = false, alarm = false;
    for (const WorldEvent &e : m_seen) {
        two = two
              || (e.kind == WorldEventKind::Failed && e.action == "two"
                  && e.reason == "robot link lost");
        alarm = alarm
                || (e.kind == WorldEventKind::Alarm
                    && e.reason == "robot link lost (robot shut down): reconnecting");
    }
    EXPECT_TRUE(two);
    EXPECT_TRUE(alarm);
    EXPECT_FALSE(link.isRunning("one"));
    // While down, a start fails at once; then the link comes back by itself.
    std::vector<WorldEvent> now = link.start(test::moveCall("three", "bras1", {0, 0, 0}));
    if (!link.isConnected()) {
        ASSERT_EQ(now.size(), 1u);
        EXPECT_EQ(now[0].reason, "robot link lost");
    }
    ASSERT_TRUE(test::waitUntil([&] { return link.isConnected() && m_server.connections() == 2; }));
    EXPECT_GE(changes.count(), 2);
    ASSERT_TRUE(test::waitUntil([&] { return m_server.received("subscribe").size() == 4; }));
}

TEST_F(RobotLinkTest, MalformedMessagesRaiseAlarmsAndTheGoalStillEnds) {
    m_server.setBehaviour("/bras1/move_to", {RosbridgeTestServer::Play::Malformed, 10, ""});
    RobotLink &link = connect();
    link.start(test::moveCall("go", "bras1", {0.4, 0.0, 0.3}));
    ASSERT_TRUE(waitFor(WorldEventKind::Ended, "go"));
    std::vector<std::string> alarms;
    for (const WorldEvent &e : m_seen)
        if (e.kind == WorldEventKind::Alarm)
            alarms.push_back(e.reason);
    EXPECT_EQ(alarms, (std::vector<std::string>{
                          "malformed message from the robot: not JSON",
                          "malformed message from the robot: action_result without an \"id\"",
                          "malformed message from the robot: no \"op\"",
                          "malformed message from the robot: unexpected op \"frobnicate\""}));
}

TEST_F(RobotLinkTest, AServiceMappingCallsTheService) {
    m_bridge.primitives["grasp"] = {PrimitiveMapping::Kind::Service,
                                    "/{effector}/grip",
                                    "cell/srv/Grip",
                                    {{"what", {{"param", "object"}}}},
                                    1.0};
    RobotLink &link = connect();
    link.start({"take",
                "grasp",
                {{"effector", std::string("bras1")}, {"object", std::string("male")}},
                0});
    ASSERT_TRUE(waitFor(WorldEventKind::Ended, "take"));
    json call = m_server.received("call_service").front();
    EXPECT_EQ(call["service"], "/bras1/grip");
    EXPECT_EQ(call["type"], "cell/srv/Grip");
    EXPECT_EQ(call["args"], (json{{"what", "male"}}));
}

TEST_F(RobotLinkTest, UnmappedPrimitivesFailAtOnceAndWaitRunsOnRobotTime) {
    m_bridge.primitives.erase("move");
    RobotLink &link = connect();
    std::vector<WorldEvent> now = link.start(test::moveCall("go", "bras1", {0, 0, 0}));
    ASSERT_EQ(now.size(), 1u);
    EXPECT_EQ(now[0].kind, WorldEventKind::Failed);
    EXPECT_EQ(now[0].reason, "the bridge file maps no primitive 'move'");
    EXPECT_TRUE(link.start({"pause", "wait", {}, 0.03}).empty());
    ASSERT_TRUE(waitFor(WorldEventKind::Ended, "pause"));
    EXPECT_GE(*link.clock(), 0.03);
}

} // namespace
} // namespace yalta::robot
