#include "rosbridge_test_server.h"

#include <QAbstractSocket>
#include <QHostAddress>

namespace yalta::robot::test {

using nlohmann::json;

RosbridgeTestServer::RosbridgeTestServer(QObject *parent, quint16 port)
    : QObject(parent)
    , m_server("yalta test rosbridge", QWebSocketServer::NonSecureMode) {
    m_server.listen(QHostAddress::LocalHost, port); // loopback only
    connect(&m_server, &QWebSocketServer::newConnection, this, &RosbridgeTestServer::accept);
}

RosbridgeTestServer::~RosbridgeTestServer() {
    m_goals.clear();
    for (QWebSocket *c : m_clients) {
        c->disconnect(this);
        c->abort();
        delete c;
    }
}

std::string RosbridgeTestServer::url() const {
    return "ws://127.0.0.1:" + std::to_string(m_server.serverPort());
}

std::vector<json> RosbridgeTestServer::received(const std::string &op) const {
    std::vector<json> out;
    for (const json &m : m_received)
        if (m.value("op", "") == op)
            out.push_back(m);
    return out;
}

void RosbridgeTestServer::accept() {
    while (QWebSocket *client = m_server.nextPendingConnection()) {
        ++m_connections;
        m_clients.push_back(client);
        // As rosbridge's server does (tornado's set_nodelay): no Nagle delay. The accepted
        // TCP sockets are the server's children, or the WebSocket's.
        for (QAbstractSocket *tcp : m_server.findChildren<QAbstractSocket *>())
            tcp->setSocketOption(QAbstractSocket::LowDelayOption, 1);
        for (QAbstractSocket *tcp : client->findChildren<QAbstractSocket *>())
            tcp->setSocketOption(QAbstractSocket::LowDelayOption, 1);
        connect(client, &QWebSocket::textMessageReceived, this,
                [this, client](const QString &text) { message(client, text); });
        connect(client, &QWebSocket::disconnected, this, [this, client] {
            std::erase(m_clients, client);
            for (auto &[topic, subs] : m_subscribers)
                std::erase(subs, client);
            for (auto it = m_goals.begin(); it != m_goals.end();)
                it = it->second.client == client ? m_goals.erase(it) : std::next(it);
            client->deleteLater();
        });
    }
}

void RosbridgeTestServer::send(QWebSocket *client, const json &op) {
    client->sendTextMessage(QString::fromStdString(op.dump()));
}

void RosbridgeTestServer::publish(const std::string &topic, const json &msg) {
    for (QWebSocket *c : m_subscribers[topic])
        send(c, {{"op", "publish"}, {"topic", topic}, {"msg", msg}});
}

void RosbridgeTestServer::dropClients() {
    for (QWebSocket *c : std::vector<QWebSocket *>(m_clients))
        c->close(QWebSocketProtocol::CloseCodeGoingAway, "robot shut down");
}

void RosbridgeTestServer::message(QWebSocket *client, const QString &text) {
    json op = json::parse(text.toStdString(), nullptr, false);
    if (!op.is_object())
        return;
    m_received.push_back(op);
    const std::string name = op.value("op", "");
    if (name == "subscribe") {
        m_subscribers[op.value("topic", "")].push_back(client);
    } else if (name == "send_action_goal") {
        goal(client, op);
    } else if (name == "cancel_action_goal") {
        std::string id = op.value("id", "");
        if (m_goals.count(id))
            finish(id, 5, json::object()); // CANCELED
    } else if (name == "call_service") {
        std::string id = op.value("id", ""), service = op.value("service", "");
        QTimer::singleShot(m_default.delayMs, client, [this, client, id, service] {
            send(client, {{"op", "service_response"},
                          {"id", id},
                          {"service", service},
                          {"values", {{"success", true}, {"message", ""}}},
                          {"result", true}});
        });
    }
    emit operation(QString::fromStdString(name));
}

void RosbridgeTestServer::goal(QWebSocket *client, const json &op) {
    const std::string id = op.value("id", ""), action = op.value("action", "");
    auto found = m_behaviours.find(action);
    Behaviour b = found == m_behaviours.end() ? m_default : found->second;
    if (b.play == Play::Reject) {
        send(client, {{"op", "status"},
                      {"level", "error"},
                      {"id", id},
                      {"msg", "goal rejected by the action server " + action}});
        return;
    }
    if (b.play == Play::Silent)
        return;
    if (b.play == Play::Malformed) {
        client->sendTextMessage("not json {");
        send(client, {{"op", "action_result"}, {"status", 4}}); // no id
        send(client, {{"no_op", true}});
        send(client, {{"op", "frobnicate"}});
    }
    PendingGoal &pending = m_goals[id];
    pending.client = client;
    pending.goal = op;
    // The goal is accepted: the first feedback says so.
    send(client, {{"op", "action_feedback"},
                  {"id", id},
                  {"action", action},
                  {"values", {{"progress", 0.0}}}});
    if (b.play == Play::Hang)
        return;
    pending.timer = std::make_unique<QTimer>();
    pending.timer->setSingleShot(true);
    connect(pending.timer.get(), &QTimer::timeout, this, [this, id, b, client] {
        if (b.play == Play::Close) {
            client->close(QWebSocketProtocol::CloseCodeGoingAway, "robot shut down");
            return;
        }
        if (b.play == Play::Abort) {
            finish(id, 6, {{"message", b.text.empty() ? "aborted" : b.text}});
            return;
        }
        // A move that succeeds leaves its arm at the target: its pose topic says so.
        const json sent = m_goals[id].goal;
        const std::string name = sent.value("action", "");
        const json args = sent.value("args", json::object());
        finish(id, 4, {{"message", "done"}});
        std::size_t slash = name.find('/', 1);
        if (slash != std::string::npos && args.contains("target"))
            publish(name.substr(0, slash) + "/pose",
                    {{"header", {{"frame_id", "cell"}}},
                     {"pose",
                      {{"position", args["target"]},
                       {"orientation", {{"x", 0}, {"y", 0}, {"z", 0}, {"w", 1}}}}}});
    });
    pending.timer->start(b.delayMs);
}

void RosbridgeTestServer::finish(const std::string &id, int status, const json &values) {
    auto it = m_goals.find(id);
    if (it == m_goals.end())
        return;
    QWebSocket *client = it->second.client;
    std::string action = it->second.goal.value("action", "");
    // Dropped later: this may run from the goal's own timer.
    if (QTimer *t = it->second.timer.release())
        t->deleteLater();
    m_goals.erase(it);
    send(client, {{"op", "action_result"},
                  {"id", id},
                  {"action", action},
                  {"values", values},
                  {"status", status},
                  {"result", status == 4}});
}

} // namespace yalta::robot::test
