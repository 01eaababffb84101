#pragma once

#include "control/robot.h"
#include "kb/knowledge_base.h"
#include "robot/bridge_file.h"
#include "robot/rosbridge_client.h"

#include <QElapsedTimer>
#include <QObject>
#include <QTimer>
#include <QUrl>
#include <map>
#include <memory>
#include <set>
#include <string>
#include <vector>

namespace yalta::robot {

// A ROS 2 robot behind the controller's robot seam, through rosbridge v2: a primitive's
// start sends the goal its bridge mapping builds (send_action_goal, or call_service),
// stop and cancel cancel it (cancel_action_goal), back sends it again; results, feedback,
// status errors and topic messages become the controller's events and the KB's values,
// handed over by poll() at the robot's time. A lost connection traps every running
// action ("robot link lost") and raises an alarm; the client reconnects with back-off.
// Robot time is wall-clock time since startClock(). Event-driven, single-threaded.
class RobotLink : public QObject, public control::Robot {
    Q_OBJECT

public:
    static constexpr int kSucceeded = 4; // action_msgs/msg/GoalStatus
    static constexpr int kCanceled = 5;
    static constexpr int kAborted = 6;

    RobotLink(BridgeFile bridge, kb::KnowledgeBase &kb, QUrl url, QObject *parent = nullptr);
    ~RobotLink() override;

    // Connects, and keeps reconnecting after a drop until close().
    void open();
    void close();
    bool isConnected() const { return m_client.isConnected(); }
    const QUrl &url() const { return m_client.url(); }
    // Publishes an alarm of the run on the bridge's alarm_topic, when it has one and the
    // link is up (an alarm while the link is down is the operator's alone).
    void publishAlarm(const std::string &text);
    // Robot time starts at 0 now (the run's first reaction).
    void startClock() { m_clock.start(); }

    std::vector<world::WorldEvent> start(const world::PrimitiveCall &call) override;
    void stop(const std::string &action) override;
    void back(const std::string &action) override;
    void cancel(const std::string &action) override;
    bool isRunning(const std::string &action) const override;
    std::vector<world::WorldEvent> tick(double dt) override;
    std::optional<double> clock() const override;
    bool pending() const override { return !m_events.empty() || !m_updates.empty(); }
    std::vector<world::WorldEvent> poll() override;

signals:
    // The connection came up or went down.
    void linkChanged(bool up);
    // Something is pending for the controller: the driver should advance it.
    void arrived();

private:
    struct Goal {
        world::PrimitiveCall call;
        const PrimitiveMapping *mapping = nullptr; // none: a local wait
        std::string id;                            // of the goal or call on the wire
        std::string name;                          // the action's or service's name
        bool accepted = false;
        bool halted = false;
        std::unique_ptr<QTimer> timer; // the acceptance timeout, or the local wait
        double remaining = 0.0;        // a local wait: what is left of it, in s
        qint64 startedAt = 0;          // ms on the clock, for a local wait
    };

    std::string send(Goal &goal);
    void sendCancel(const Goal &goal);
    void received(const nlohmann::json &message);
    void actionResult(const nlohmann::json &message);
    void feedback(const nlohmann::json &message);
    void serviceResponse(const nlohmann::json &message);
    void status(const nlohmann::json &message);
    void published(const nlohmann::json &message);
    void up();
    void down(const std::string &why);
    void push(world::WorldEventKind kind, const std::string &action, const std::string &reason);
    void malformed(const std::string &what);
    Goal *byId(const nlohmann::json &message, std::string &action);
    void startLocal(Goal &goal, double seconds);
    void forget(const std::string &action);

    BridgeFile m_bridge;
    kb::KnowledgeBase &m_kb;
    RosbridgeClient m_client;
    QElapsedTimer m_clock;
    std::map<std::string, Goal> m_goals;      // by action
    std::map<std::string, std::string> m_ids; // wire id -> action
    std::vector<world::WorldEvent> m_events;
    std::vector<std::pair<std::string, expr::Value>> m_updates; // KB path, value
    std::set<std::size_t> m_topicsInError; // one alarm per topic until it reads again
    long m_nextId = 0;
};

} // namespace yalta::robot
