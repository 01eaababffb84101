#pragma once

#include <QObject>
#include <QTimer>
#include <QWebSocket>
#include <QWebSocketServer>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace yalta::robot::test {

// A rosbridge v2 server on loopback that plays the two-arm cell (bras1, bras2): each
// action name behaves as told (succeeds after a delay, aborts, rejects the goal, never
// answers, closes the connection mid-action, sends malformed messages first); a move
// that succeeds publishes the arm's new pose on /ARM/pose, as a robot's state topic does.
// Short delays (tens of ms), no sleeps: everything runs from the event loop.
class RosbridgeTestServer : public QObject {
    Q_OBJECT

public:
    enum class Play { Succeed, Abort, Reject, Silent, Hang, Close, Malformed };
    struct Behaviour {
        Play play = Play::Succeed;
        int delayMs = 20;
        std::string text; // an abort's message
    };

    // On a free port, or on `port` (by hand: the usual 9090).
    explicit RosbridgeTestServer(QObject *parent = nullptr, quint16 port = 0);
    ~RosbridgeTestServer() override;

    // ws://127.0.0.1:PORT
    std::string url() const;
    void setBehaviour(const std::string &action, Behaviour behaviour) {
        m_behaviours[action] = behaviour;
    }
    void setDefault(Behaviour behaviour) { m_default = behaviour; }
    // Publishes a message on a topic to the clients that subscribed to it.
    void publish(const std::string &topic, const nlohmann::json &msg);
    // Ends a goal that hangs as SUCCEEDED now (the benchmark's result on the wire).
    void succeed(const std::string &id) { finish(id, 4, nlohmann::json::object()); }
    // Closes every client connection (the robot's network goes away).
    void dropClients();
    // Every operation received, in order.
    const std::vector<nlohmann::json> &received() const { return m_received; }
    std::vector<nlohmann::json> received(const std::string &op) const;
    int connections() const { return m_connections; }

signals:
    void operation(const QString &op);

private:
    struct PendingGoal {
        QWebSocket *client = nullptr;
        nlohmann::json goal;
        std::unique_ptr<QTimer> timer;
    };

    void accept();
    void message(QWebSocket *client, const QString &text);
    void goal(QWebSocket *client, const nlohmann::json &op);
    void send(QWebSocket *client, const nlohmann::json &op);
    void finish(const std::string &id, int status, const nlohmann::json &values);

    QWebSocketServer m_server;
    std::vector<QWebSocket *> m_clients;
    std::map<std::string, std::vector<QWebSocket *>> m_subscribers; // by topic
    std::map<std::string, Behaviour> m_behaviours;
    Behaviour m_default;
    std::map<std::string, PendingGoal> m_goals; // by id
    std::vector<nlohmann::json> m_received;
    int m_connections = 0;
};

} // namespace yalta::robot::test
