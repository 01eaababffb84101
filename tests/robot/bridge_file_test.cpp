// The bridge file (docs/bridge.md): what parses, what is refused and where, and the two
// conversions it drives (a goal from its template, a KB value from a topic's field).
#include "robot/bridge_file.h"
#include "robot/goal_builder.h"
#include "robot/topic_field.h"
#include "robot_test_support.h"

#include <gtest/gtest.h>

namespace yalta::robot {
namespace {

using nlohmann::json;

TEST(BridgeFile, TheExampleOfTheTwoArmCellParses) {
    BridgeFile bridge = test::exampleBridge();
    ASSERT_EQ(bridge.primitives.count("move"), 1u);
    const PrimitiveMapping &move = bridge.primitives.at("move");
    EXPECT_EQ(move.kind, PrimitiveMapping::Kind::Action);
    EXPECT_EQ(move.name, "/{effector}/move_to");
    EXPECT_EQ(move.type, "yalta_cell_msgs/action/MoveTo");
    EXPECT_EQ(move.acceptTimeout, 5.0);
    ASSERT_EQ(bridge.topics.size(), 2u);
    EXPECT_EQ(bridge.topics[0].topic, "/bras1/pose");
    EXPECT_EQ(bridge.topics[0].field, "pose.position");
    EXPECT_EQ(bridge.topics[0].kb, "bras1.position");
}

TEST(BridgeFile, ServicesTimeoutsAndDefaults) {
    Result<BridgeFile> bridge = parseBridge(R"({"bridge": 1, "accept_timeout": 0,
        "primitives": {"grasp": {"service": "/{effector}/grip", "type": "cell/srv/Grip",
                                 "request": {"what": {"param": "object"}}},
                       "move": {"action": "/m", "type": "t/action/M", "accept_timeout": 2}}})");
    ASSERT_TRUE(bridge) << bridge.error();
    EXPECT_EQ(bridge.value().primitives.at("grasp").kind, PrimitiveMapping::Kind::Service);
    EXPECT_FALSE(bridge.value().primitives.at("grasp").acceptTimeout); // 0 is off
    EXPECT_EQ(bridge.value().primitives.at("move").acceptTimeout, 2.0);
}

struct BadBridge {
    const char *text;
    const char *error;
};

class BadBridgeFile : public ::testing::TestWithParam<BadBridge> {};

TEST_P(BadBridgeFile, IsRefusedWithItsPointer) {
    Result<BridgeFile> bridge = parseBridge(GetParam().text);
    ASSERT_FALSE(bridge);
    EXPECT_EQ(bridge.error(), GetParam().error);
}

INSTANTIATE_TEST_SUITE_P(
    Pointers,
    BadBridgeFile,
    ::testing::Values(
        BadBridge{"{", "/: not JSON"},
        BadBridge{"[]", "/: must be an object"},
        BadBridge{"{}", "/: needs \"bridge\": 1"},
        BadBridge{R"({"bridge": 2})", "/bridge: needs \"bridge\": 1"},
        BadBridge{R"({"bridge": 1, "primitves": {}})", "/primitves: unknown key"},
        BadBridge{R"({"bridge": 1, "primitives": {"fly": {}}})",
                  "/primitives/fly: no such primitive (move, track, grasp, release, insert, "
                  "align, turn, wait)"},
        BadBridge{R"({"bridge": 1, "primitives": {"move": {"type": "t"}}})",
                  "/primitives/move: needs \"action\" or \"service\" (one of them)"},
        BadBridge{R"({"bridge": 1, "primitives": {"move": {"action": "/m"}}})",
                  "/primitives/move: needs \"type\""},
        BadBridge{R"({"bridge": 1, "primitives": {"move": {"action": "/m", "type": 3}}})",
                  "/primitives/move/type: must be a non-empty string"},
        BadBridge{R"({"bridge": 1, "primitives": {"move": {"action": "/m", "type": "t",
                      "goal": {"pose": {"target": {"param": "target", "as": "quat"}}}}}})",
                  "/primitives/move/goal/pose/target/as: must be \"point\" or \"array\""},
        BadBridge{R"({"bridge": 1, "primitives": {"move": {"action": "/m", "type": "t",
                      "goal": {"a": [1, {"param": "x", "kb": "y"}]}}}})",
                  "/primitives/move/goal/a/1: a substitution takes \"param\" or \"kb\", not "
                  "both"},
        BadBridge{R"({"bridge": 1, "accept_timeout": -1})",
                  "/accept_timeout: must be a number of seconds, 0 or more"},
        BadBridge{R"({"bridge": 1, "topics": {}})", "/topics: must be an array"},
        BadBridge{R"({"bridge": 1, "alarm_topic": "alarms"})", "/alarm_topic: must start with /"},
        BadBridge{R"({"bridge": 1, "topics": [{"topic": "p", "kb": "a.b"}]})",
                  "/topics/0/topic: must start with /"},
        BadBridge{R"({"bridge": 1, "topics": [{"topic": "/p", "kb": "position"}]})",
                  "/topics/0/kb: must be OBJECT.ATTRIBUTE"},
        BadBridge{R"({"bridge": 1, "topics": [{"topic": "/p", "kb": "a.b", "field": 1}]})",
                  "/topics/0/field: must be a string"}));

TEST(BridgeFile, AFileSaysItsNameFirst) {
    Result<BridgeFile> bridge = readBridgeFile(std::string(YALTA_SOURCE_DIR) + "/README.md");
    ASSERT_FALSE(bridge);
    EXPECT_EQ(bridge.error(), std::string(YALTA_SOURCE_DIR) + "/README.md: error: /: not JSON");
}

TEST(GoalBuilder, ParametersAndKbPathsFillTheTemplate) {
    kb::WorldFile world = test::defaultWorld();
    world::PrimitiveCall call = test::moveCall("a", "bras1", {0.4, 0.0, 0.3});
    json templ = {{"target", {{"param", "target"}}},
                  {"as_array", {{"param", "target"}, {"as", "array"}}},
                  {"speed", {{"kb", "{effector}.speed"}}},
                  {"fixed", {{"frame", "cell"}, {"list", {1, 2}}}}};
    Result<json> goal = buildGoal(templ, call, world.kb);
    ASSERT_TRUE(goal) << goal.error();
    EXPECT_EQ(goal.value()["target"], (json{{"x", 0.4}, {"y", 0.0}, {"z", 0.3}}));
    EXPECT_EQ(goal.value()["as_array"], (json{0.4, 0.0, 0.3}));
    EXPECT_EQ(goal.value()["speed"], 0.3);
    EXPECT_EQ(goal.value()["fixed"], (json{{"frame", "cell"}, {"list", {1, 2}}}));
    EXPECT_EQ(expandName("/{effector}/move_to", call).value(), "/bras1/move_to");
    EXPECT_EQ(buildGoal({{"x", {{"param", "nope"}}}}, call, world.kb).error(),
              "primitive move has no argument 'nope'");
    EXPECT_EQ(buildGoal({{"x", {{"kb", "ghost.speed"}}}}, call, world.kb).error(),
              "the knowledge base has no 'ghost.speed'");
}

TEST(TopicField, PointsArraysAndScalarsBecomeKbValues) {
    json pose = {{"pose", {{"position", {{"x", 1}, {"y", 2}, {"z", 3}}}, {"ok", true}}},
                 {"v", {4, 5, 6}},
                 {"n", 0.5},
                 {"s", "idle"}};
    EXPECT_EQ(topicField(pose, "pose.position").value(), expr::Value(expr::Vec3{1, 2, 3}));
    EXPECT_EQ(topicField(pose, "v").value(), expr::Value(expr::Vec3{4, 5, 6}));
    EXPECT_EQ(topicField(pose, "pose.ok").value(), expr::Value(true));
    EXPECT_EQ(topicField(pose, "n").value(), expr::Value(0.5));
    EXPECT_EQ(topicField(pose, "s").value(), expr::Value(std::string("idle")));
    EXPECT_EQ(topicField(pose, "pose.orientation").error(),
              "the message has no field 'pose.orientation'");
    EXPECT_EQ(topicField(pose, "pose").error(),
              "the field 'pose' is no vector, number, boolean or string");
}

} // namespace
} // namespace yalta::robot
