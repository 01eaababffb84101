#pragma once

#include "util/result.h"

#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

namespace yalta::robot {

// How one primitive runs on the robot: a ROS 2 action (send_action_goal) or a service
// (call_service). Names may hold {arg} placeholders, replaced by the primitive's
// arguments ("/{effector}/move_to"); the goal (or request) is a template whose
// {"param": ARG} and {"kb": PATH} objects are replaced by values (goal_builder.h).
struct PrimitiveMapping {
    enum class Kind { Action, Service };
    Kind kind = Kind::Action;
    std::string name; // the action's or the service's name
    std::string type; // its ROS 2 type: pkg/action/Name, pkg/srv/Name
    nlohmann::json goal = nlohmann::json::object();
    // s: a goal the server says nothing about (no feedback, no result) for this long is
    // trapped; none: wait for the result (the duration's maximum still raises `late`).
    std::optional<double> acceptTimeout;
};

// A KB attribute fed from a topic: each message's field at `field` (a dotted path,
// "pose.position"; "" for the whole message) is written to `kb` ("bras1.position"),
// a {x, y, z} object or a 3-number array as the KB's vector.
struct TopicMapping {
    std::string topic;
    std::string type; // optional: rosbridge infers it when empty
    std::string field;
    std::string kb;
};

// A bridge file, B.bridge.json (docs/bridge.md): the plan's world mapped onto a robot.
struct BridgeFile {
    std::map<std::string, PrimitiveMapping> primitives; // by primitive: move, grasp...
    std::vector<TopicMapping> topics;
    // Where the run's alarms go on the robot's side (advertised, std_msgs/msg/String),
    // for the cell's dashboards; "" for nowhere.
    std::string alarmTopic;
    double acceptTimeout = 5.0;    // s, each mapping's default
    double connectTimeout = 5.0;   // s: the first connection, before the run starts
    double reconnectInitial = 0.5; // s: the back-off's first delay, doubled each time
    double reconnectMax = 8.0;     // s: ... up to this
};

// The bridge file's text checked whole: an error is "/json/pointer: reason" (the
// root is "/"), the first one found.
Result<BridgeFile> parseBridge(const std::string &text);
// The file read and parsed; an error is "FILE: error: /json/pointer: reason".
Result<BridgeFile> readBridgeFile(const std::string &path);

} // namespace yalta::robot
