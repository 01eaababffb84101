#include "robot/robot_link.h"

#include "robot/goal_builder.h"
#include "robot/topic_field.h"

namespace yalta::robot {

using nlohmann::json;
using world::WorldEventKind;

namespace {

const char *statusName(int status) {
    switch (status) {
    case 1:
        return "ACCEPTED";
    case 2:
        return "EXECUTING";
    case 3:
        return "CANCELING";
    case RobotLink::kSucceeded:
        return "SUCCEEDED";
    case RobotLink::kCanceled:
        return "CANCELED";
    case RobotLink::kAborted:
        return "ABORTED";
    default:
        return "UNKNOWN";
    }
}

// The words a result or a response carries, for the reason of a trap: the first string
// field among the usual ones, else the values themselves.
std::string textOf(const json &values) {
    if (values.is_string())
        return values.get<std::string>();
    if (values.is_object())
        for (const char *key : {"message", "error_message", "error", "text", "reason"})
            if (values.contains(key) && values[key].is_string())
                return values[key].get<std::string>();
    return values.is_null() || values.empty() ? "" : values.dump();
}

} // namespace

RobotLink::RobotLink(BridgeFile bridge, kb::KnowledgeBase &kb, QUrl url, QObject *parent)
    : QObject(parent)
    , m_bridge(std::move(bridge))
    , m_kb(kb)
    , m_client(std::move(url), m_bridge.reconnectInitial, m_bridge.reconnectMax) {
    m_client.onMessage = [this](const json &m) {
        received(m);
    };
    m_client.onMalformed = [this](const std::string &what) {
        malformed(what);
    };
    m_client.onUp = [this] {
        up();
    };
    m_client.onDown = [this](const std::string &why) {
        down(why);
    };
}

RobotLink::~RobotLink() {
    m_client.onMessage = nullptr;
    m_client.onMalformed = nullptr;
    m_client.onUp = nullptr;
    m_client.onDown = nullptr;
}

void RobotLink::open() {
    m_client.open();
}

void RobotLink::close() {
    for (auto &[action, goal] : m_goals)
        if (goal.mapping && !goal.halted)
            sendCancel(goal); // nothing keeps moving once the run is over
    m_client.close();
}

void RobotLink::forget(const std::string &action) {
    auto it = m_goals.find(action);
    if (it == m_goals.end())
        return;
    // Its timer may be the one whose timeout runs now: deleted once back in the loop.
    if (QTimer *timer = it->second.timer.release()) {
        timer->stop();
        timer->deleteLater();
    }
    m_goals.erase(it);
}

std::optional<double> RobotLink::clock() const {
    return m_clock.isValid() ? m_clock.nsecsElapsed() / 1e9 : 0.0;
}

void RobotLink::push(WorldEventKind kind, const std::string &action, const std::string &reason) {
    m_events.push_back({kind, action, reason, 0.0});
    emit arrived();
}

void RobotLink::malformed(const std::string &what) {
    push(WorldEventKind::Alarm, "", "malformed message from the robot: " + what);
}

std::vector<world::WorldEvent> RobotLink::poll() {
    for (auto &[path, value] : m_updates) {
        std::optional<expr::Value> now = m_kb.read(path);
        if (now && *now == value)
            continue; // a pose that did not move is no change
        Status set = m_kb.setValue(path, value);
        if (!set)
            m_events.push_back({WorldEventKind::Alarm, "", path + ": " + set.error(), 0.0});
    }
    m_updates.clear();
    return std::exchange(m_events, {});
}

std::vector<world::WorldEvent> RobotLink::tick(double) {
    return {}; // what the robot says comes through poll(), at its own time
}

bool RobotLink::isRunning(const std::string &action) const {
    return m_goals.count(action) > 0;
}

std::vector<world::WorldEvent> RobotLink::start(const world::PrimitiveCall &call) {
    auto failed = [&](const std::string &reason) {
        return std::vector<world::WorldEvent>{{WorldEventKind::Failed, call.action, reason, 0.0}};
    };
    auto mapping = m_bridge.primitives.find(call.primitive);
    Goal goal;
    goal.call = call;
    if (mapping == m_bridge.primitives.end()) {
        // A class without a primitive waits its nominal duration: on robot time, here.
        if (call.primitive != "wait")
            return failed("the bridge file maps no primitive '" + call.primitive + "'");
        Goal &local = m_goals[call.action] = std::move(goal);
        startLocal(local, call.duration);
        return {};
    }
    goal.mapping = &mapping->second;
    if (!m_client.isConnected())
        return failed("robot link lost");
    Result<std::string> name = expandName(goal.mapping->name, call);
    if (!name)
        return failed("bridge: " + name.error());
    goal.name = name.value();
    std::string problem = send(goal);
    if (!problem.empty())
        return failed(problem);
    m_goals[call.action] = std::move(goal);
    return {};
}

void RobotLink::startLocal(Goal &goal, double seconds) {
    goal.remaining = seconds;
    goal.startedAt = m_clock.isValid() ? m_clock.elapsed() : 0;
    goal.timer = std::make_unique<QTimer>();
    goal.timer->setSingleShot(true);
    goal.timer->setTimerType(Qt::PreciseTimer);
    std::string action = goal.call.action;
    connect(goal.timer.get(), &QTimer::timeout, this, [this, action] {
        forget(action);
        push(WorldEventKind::Ended, action, "");
    });
    goal.timer->start(static_cast<int>(seconds * 1000));
}

std::string RobotLink::send(Goal &goal) {
    Result<json> args = buildGoal(goal.mapping->goal, goal.call, m_kb);
    if (!args)
        return "bridge: " + args.error();
    goal.id = "yalta_" + std::to_string(++m_nextId);
    goal.accepted = false;
    goal.halted = false;
    json op;
    if (goal.mapping->kind == PrimitiveMapping::Kind::Action)
        op = {{"op", "send_action_goal"},          {"id", goal.id},        {"action", goal.name},
              {"action_type", goal.mapping->type}, {"args", args.value()}, {"feedback", true}};
    else
        op = {{"op", "call_service"},
              {"id", goal.id},
              {"service", goal.name},
              {"type", goal.mapping->type},
              {"args", args.value()}};
    if (!m_client.send(op))
        return "robot link lost";
    m_ids[goal.id] = goal.call.action;
    goal.timer.reset();
    if (goal.mapping->acceptTimeout) {
        goal.timer = std::make_unique<QTimer>();
        goal.timer->setSingleShot(true);
        std::string action = goal.call.action, id = goal.id;
        double seconds = *goal.mapping->acceptTimeout;
        connect(goal.timer.get(), &QTimer::timeout, this, [this, action, id, seconds] {
            auto it = m_goals.find(action);
            if (it == m_goals.end() || it->second.id != id || it->second.accepted)
                return;
            sendCancel(it->second);
            forget(it->first);
            push(WorldEventKind::Failed, action,
                 "goal not accepted within " + expr::numberText(seconds) + " s");
        });
        goal.timer->start(static_cast<int>(seconds * 1000));
    }
    return "";
}

void RobotLink::sendCancel(const Goal &goal) {
    m_ids.erase(goal.id);
    if (goal.mapping && goal.mapping->kind == PrimitiveMapping::Kind::Action)
        m_client.send({{"op", "cancel_action_goal"}, {"id", goal.id}, {"action", goal.name}});
    // A service call cannot be taken back: its response is ignored (its id is forgotten).
}

void RobotLink::stop(const std::string &action) {
    auto it = m_goals.find(action);
    if (it == m_goals.end() || it->second.halted)
        return;
    Goal &goal = it->second;
    goal.halted = true;
    if (!goal.mapping) {
        goal.timer->stop();
        goal.remaining = std::max(0.0, goal.remaining - (m_clock.elapsed() - goal.startedAt) / 1e3);
        return;
    }
    // A ROS 2 action cannot pause: the goal is cancelled, and back sends it again.
    goal.timer.reset();
    sendCancel(goal);
}

void RobotLink::back(const std::string &action) {
    auto it = m_goals.find(action);
    if (it == m_goals.end() || !it->second.halted)
        return;
    Goal &goal = it->second;
    if (!goal.mapping) {
        startLocal(goal, goal.remaining);
        return;
    }
    std::string problem = send(goal);
    if (!problem.empty()) {
        forget(it->first);
        push(WorldEventKind::Failed, action, problem);
    }
}

void RobotLink::cancel(const std::string &action) {
    auto it = m_goals.find(action);
    if (it == m_goals.end())
        return;
    if (it->second.mapping && !it->second.halted)
        sendCancel(it->second);
    forget(it->first);
}

RobotLink::Goal *RobotLink::byId(const json &message, std::string &action) {
    if (!message.contains("id") || !message["id"].is_string()) {
        malformed(message["op"].get<std::string>() + " without an \"id\"");
        return nullptr;
    }
    auto id = m_ids.find(message["id"].get<std::string>());
    if (id == m_ids.end())
        return nullptr; // a goal cancelled or forgotten: what it says no longer matters
    action = id->second;
    auto goal = m_goals.find(action);
    return goal == m_goals.end() || goal->second.id != id->first ? nullptr : &goal->second;
}

void RobotLink::received(const json &message) {
    const std::string op = message["op"].get<std::string>();
    if (op == "action_result")
        actionResult(message);
    else if (op == "action_feedback")
        feedback(message);
    else if (op == "service_response")
        serviceResponse(message);
    else if (op == "status")
        status(message);
    else if (op == "publish")
        published(message);
    else
        malformed("unexpected op \"" + op + "\"");
}

void RobotLink::actionResult(const json &message) {
    std::string action;
    Goal *goal = byId(message, action);
    if (!goal)
        return;
    if (!message.contains("status") || !message["status"].is_number_integer()) {
        m_ids.erase(goal->id);
        forget(action);
        push(WorldEventKind::Failed, action, "malformed action_result: no integer \"status\"");
        return;
    }
    int status = message["status"].get<int>();
    std::string text = textOf(message.value("values", json()));
    m_ids.erase(goal->id);
    forget(action);
    if (status == kSucceeded)
        push(WorldEventKind::Ended, action, "");
    else
        push(WorldEventKind::Failed, action,
             std::string(statusName(status)) + (text.empty() ? "" : ": " + text));
}

void RobotLink::feedback(const json &message) {
    std::string action;
    Goal *goal = byId(message, action);
    if (!goal)
        return;
    goal->accepted = true;
    goal->timer.reset();
    push(WorldEventKind::Feedback, action, message.value("values", json::object()).dump());
}

void RobotLink::serviceResponse(const json &message) {
    std::string action;
    Goal *goal = byId(message, action);
    if (!goal)
        return;
    json values = message.value("values", json());
    bool ok = message.value("result", false) == true;
    // A response whose values say success: false (std_srvs/Trigger and its kind) failed.
    if (ok && values.is_object() && values.contains("success") && values["success"] == false)
        ok = false;
    std::string text = textOf(values);
    m_ids.erase(goal->id);
    forget(action);
    if (ok)
        push(WorldEventKind::Ended, action, "");
    else
        push(WorldEventKind::Failed, action,
             "service failed" + (text.empty() ? std::string() : ": " + text));
}

void RobotLink::status(const json &message) {
    std::string level = message.value("level", "");
    std::string text = message.contains("msg") && message["msg"].is_string()
                           ? message["msg"].get<std::string>()
                           : std::string();
    if (level != "error")
        return; // info and warnings are rosbridge's chatter
    if (message.contains("id") && message["id"].is_string()) {
        std::string action;
        if (Goal *goal = byId(message, action)) {
            // An error about a goal before anything else: it was not accepted.
            std::string why = goal->accepted ? "robot error: " : "goal rejected: ";
            m_ids.erase(goal->id);
            forget(action);
            push(WorldEventKind::Failed, action, why + text);
            return;
        }
    }
    push(WorldEventKind::Alarm, "", "rosbridge: " + text);
}

void RobotLink::published(const json &message) {
    if (!message.contains("topic") || !message["topic"].is_string() || !message.contains("msg")) {
        malformed("publish without \"topic\" or \"msg\"");
        return;
    }
    const std::string topic = message["topic"].get<std::string>();
    bool any = false;
    for (std::size_t i = 0; i < m_bridge.topics.size(); ++i) {
        const TopicMapping &t = m_bridge.topics[i];
        if (t.topic != topic)
            continue;
        Result<expr::Value> value = topicField(message["msg"], t.field);
        if (!value) {
            if (m_topicsInError.insert(i).second)
                push(WorldEventKind::Alarm, "", topic + ": " + value.error());
            continue;
        }
        m_topicsInError.erase(i);
        auto same = std::find_if(m_updates.begin(), m_updates.end(),
                                 [&](const auto &u) { return u.first == t.kb; });
        if (same != m_updates.end())
            same->second = value.value(); // only the latest counts
        else
            m_updates.emplace_back(t.kb, value.value());
        any = true;
    }
    if (any)
        emit arrived();
}

void RobotLink::publishAlarm(const std::string &text) {
    if (!m_bridge.alarmTopic.empty())
        m_client.send(
            {{"op", "publish"}, {"topic", m_bridge.alarmTopic}, {"msg", {{"data", text}}}});
}

void RobotLink::up() {
    if (!m_bridge.alarmTopic.empty())
        m_client.send({{"op", "advertise"},
                       {"id", "yalta_alarms"},
                       {"topic", m_bridge.alarmTopic},
                       {"type", "std_msgs/msg/String"}});
    for (std::size_t i = 0; i < m_bridge.topics.size(); ++i) {
        const TopicMapping &t = m_bridge.topics[i];
        json op = {
            {"op", "subscribe"}, {"id", "yalta_topic_" + std::to_string(i)}, {"topic", t.topic}};
        if (!t.type.empty())
            op["type"] = t.type;
        m_client.send(op);
    }
    push(WorldEventKind::Link, "", "connected to " + m_client.url().toString().toStdString());
    emit linkChanged(true);
}

void RobotLink::down(const std::string &why) {
    // Every goal on the robot is lost with the link: its action traps, never hangs.
    for (auto it = m_goals.begin(); it != m_goals.end();) {
        if (!it->second.mapping) {
            ++it;
            continue;
        }
        if (!it->second.halted)
            m_events.push_back({WorldEventKind::Failed, it->first, "robot link lost", 0.0});
        m_ids.erase(it->second.id);
        it = m_goals.erase(it);
    }
    push(WorldEventKind::Alarm, "", "robot link lost (" + why + "): reconnecting");
    emit linkChanged(false);
}

} // namespace yalta::robot
