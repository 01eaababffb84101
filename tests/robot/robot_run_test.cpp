// yalta run --robot over the test rosbridge server, in-process: the report's §4.1 plan
// end to end, a bad bridge file, an unreachable robot, a connection lost mid-action and a
// result that never comes (late on robot time).
#include "cli/cli_commands.h"
#include "robot_test_support.h"
#include "rosbridge_test_server.h"

#include <QTemporaryDir>
#include <fstream>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <sstream>

namespace yalta::robot {
namespace {

using nlohmann::json;
using test::RosbridgeTestServer;

const std::string kSource = YALTA_SOURCE_DIR;

class RobotRunTest : public ::testing::Test {
protected:
    int run(std::vector<std::string> args) {
        m_out.str("");
        m_err.str("");
        args.insert(args.begin(), "run");
        return cli::runYalta(args, m_out, m_err);
    }
    std::string write(const std::string &name, const std::string &text) {
        std::string path = m_dir.filePath(QString::fromStdString(name)).toStdString();
        std::ofstream(path) << text;
        return path;
    }
    std::vector<json> trace() {
        std::vector<json> lines;
        std::ifstream in(tracePath());
        for (std::string line; std::getline(in, line);)
            lines.push_back(json::parse(line));
        return lines;
    }
    std::string tracePath() { return m_dir.filePath("t.jsonl").toStdString(); }
    // The bridge of the two-arm cell with some of its keys changed.
    std::string bridge(const json &changes) {
        std::ifstream in(kSource + "/plans/connecteurs.bridge.json");
        json b = json::parse(in);
        b.merge_patch(changes);
        return write("b.bridge.json", b.dump());
    }

    RosbridgeTestServer m_server;
    QTemporaryDir m_dir;
    std::ostringstream m_out, m_err;
};

TEST_F(RobotRunTest, TheConnecteursPlanRunsEndToEndOverTheLink) {
    m_server.setDefault({RosbridgeTestServer::Play::Succeed, 10, ""});
    int status = run({kSource + "/plans/connecteurs.yalta", "--robot", m_server.url(), "--bridge",
                      kSource + "/plans/connecteurs.bridge.json", "--trace", tracePath()});
    ASSERT_EQ(status, cli::kExitOk) << m_err.str();
    std::vector<json> lines = trace();
    ASSERT_FALSE(lines.empty());
    EXPECT_EQ(lines.back()["outcome"], "completed");
    std::vector<std::string> goals;
    for (const json &g : m_server.received("send_action_goal"))
        goals.push_back(g["action"]);
    // Each arm: move, grasp, move back; then the two arms align, insert, turn.
    EXPECT_EQ(std::count(goals.begin(), goals.end(), "/bras1/move_to"), 2);
    EXPECT_EQ(std::count(goals.begin(), goals.end(), "/bras2/grasp"), 1);
    EXPECT_EQ(goals.back(), "/cell/turn");
    int ends = 0, kbPoses = 0;
    for (const json &l : lines) {
        if (l.value("kind", "") == "robot" && l.value("event", "") == "end")
            ++ends;
        if (l.value("kind", "") == "kb" && l.dump().find("bras1.position") != std::string::npos)
            ++kbPoses;
    }
    EXPECT_EQ(ends, 9);
    EXPECT_GE(kbPoses, 1); // the pose topic wrote the arm's position
}

TEST_F(RobotRunTest, AMalformedBridgeFileRunsNothing) {
    std::string bad =
        write("b.bridge.json", R"({"bridge": 1, "primitives": {"move": {"action": "/m"}}})");
    int status = run({kSource + "/plans/connecteurs.yalta", "--robot", m_server.url(), "--bridge",
                      bad, "--trace", tracePath()});
    EXPECT_EQ(status, cli::kExitErrors);
    EXPECT_EQ(m_err.str(), bad + ": error: /primitives/move: needs \"type\"\n");
    EXPECT_EQ(m_server.connections(), 0);
}

TEST_F(RobotRunTest, RobotAndBridgeGoTogether) {
    EXPECT_EQ(run({kSource + "/plans/connecteurs.yalta", "--robot", m_server.url()}),
              cli::kExitUsage);
    EXPECT_NE(m_err.str().find("--robot and --bridge go together"), std::string::npos);
}

TEST_F(RobotRunTest, AnUnreachableRobotIsAnErrorNotAHang) {
    std::string b = bridge({{"connect_timeout", 0.1}, {"reconnect", {{"initial", 0.02}}}});
    int status = run({kSource + "/plans/connecteurs.yalta", "--robot", "ws://127.0.0.1:1",
                      "--bridge", b, "--trace", tracePath()});
    EXPECT_EQ(status, cli::kExitErrors);
    EXPECT_EQ(m_err.str(), "yalta: cannot reach the robot at ws://127.0.0.1:1 (within 0.1 s)\n");
}

TEST_F(RobotRunTest, ALostConnectionTrapsTheActionsAndRaisesAnAlarm) {
    m_server.setBehaviour("/bras1/move_to", {RosbridgeTestServer::Play::Close, 30, ""});
    m_server.setBehaviour("/bras2/move_to", {RosbridgeTestServer::Play::Hang, 30, ""});
    std::string b = bridge({{"reconnect", {{"initial", 0.02}}}});
    int status = run({kSource + "/plans/connecteurs.yalta", "--robot", m_server.url(), "--bridge",
                      b, "--trace", tracePath(), "--max-time", "2"});
    // Nobody answers the traps: the plan waits for the operator (stalled).
    EXPECT_EQ(status, cli::kExitNotCompleted) << m_err.str();
    int fails = 0;
    bool alarm = false;
    for (const json &l : trace()) {
        if (l.value("kind", "") == "robot" && l.value("event", "") == "fail"
            && l.value("detail", "") == "robot link lost")
            ++fails;
        alarm = alarm
                || (l.value("kind", "") == "alarm"
                    && l.dump().find("robot link lost (robot shut down)") != std::string::npos);
    }
    EXPECT_EQ(fails, 2); // both arms' moves
    EXPECT_TRUE(alarm);
    EXPECT_EQ(trace().back()["outcome"], "stalled");
}

TEST_F(RobotRunTest, AfterTheLinkComesBackTheOperatorRedoesAndThePlanCompletes) {
    // The first goal of each arm is lost with the connection; the link reconnects and the
    // operator (here a script, on robot time) redoes both: the plan then completes.
    m_server.setBehaviour("/bras1/move_to", {RosbridgeTestServer::Play::Close, 20, ""});
    m_server.setBehaviour("/bras2/move_to", {RosbridgeTestServer::Play::Hang, 20, ""});
    QObject::connect(&m_server, &RosbridgeTestServer::operation, [this](const QString &op) {
        if (op == "send_action_goal" && m_server.received("send_action_goal").size() == 2) {
            m_server.setBehaviour("/bras1/move_to", {RosbridgeTestServer::Play::Succeed, 10, ""});
            m_server.setBehaviour("/bras2/move_to", {RosbridgeTestServer::Play::Succeed, 10, ""});
        }
    });
    std::string script =
        write("redo.env", "at 0.3 send Ract(chercher_male.aller_objet, redo)\n"
                          "at 0.3 send Ract(chercher_femelle.aller_objet, redo)\n");
    std::string b = bridge({{"reconnect", {{"initial", 0.02}}}});
    int status = run({kSource + "/plans/connecteurs.yalta", "--robot", m_server.url(), "--bridge",
                      b, "--script", script, "--trace", tracePath()});
    ASSERT_EQ(status, cli::kExitOk) << m_err.str();
    EXPECT_EQ(m_server.connections(), 2);
    EXPECT_EQ(trace().back()["outcome"], "completed");
}

TEST_F(RobotRunTest, AResultThatNeverComesIsLateOnRobotTime) {
    std::string plan = write("late.yalta", R"((yalta 1)
(class aller
  (kind atomic)
  (params effecteur ou)
  (duration 0 0.1)
  (primitive move (effector effecteur) (target ou)))
(action a aller (effecteur "bras1") (ou (vec 0.4 0 0.3)))
(plan p (act ActAtom a))
)");
    m_server.setBehaviour("/bras1/move_to", {RosbridgeTestServer::Play::Hang, 10, ""});
    std::string b = bridge({{"alarm_topic", "/yalta/alarms"}});
    int status = run({plan, "--robot", m_server.url(), "--bridge", b, "--trace", tracePath(),
                      "--max-time", "0.4"});
    EXPECT_EQ(status, cli::kExitNotCompleted) << m_err.str();
    std::optional<double> late;
    bool feedback = false;
    for (const json &l : trace()) {
        if (l.value("kind", "") == "alarm" && l.value("cause", "") == "late")
            late = l["time"].get<double>();
        feedback =
            feedback || (l.value("kind", "") == "robot" && l.value("event", "") == "feedback");
    }
    ASSERT_TRUE(late) << m_out.str();
    EXPECT_GE(*late, 0.1);
    EXPECT_LT(*late, 0.4);
    EXPECT_TRUE(feedback);
    EXPECT_EQ(trace().back()["outcome"], "limit");
    // The alarm went to the robot's side too, on the advertised topic.
    ASSERT_EQ(m_server.received("advertise").size(), 1u);
    EXPECT_EQ(m_server.received("advertise")[0]["topic"], "/yalta/alarms");
    EXPECT_EQ(m_server.received("advertise")[0]["type"], "std_msgs/msg/String");
    bool published = false;
    for (const json &p : m_server.received("publish"))
        published = published
                    || (p["topic"] == "/yalta/alarms"
                        && p["msg"]["data"].get<std::string>().find(" late a: running longer")
                               != std::string::npos);
    EXPECT_TRUE(published);
}

} // namespace
} // namespace yalta::robot
