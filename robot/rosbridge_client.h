#pragma once

#include <QObject>
#include <QTimer>
#include <QUrl>
#include <QWebSocket>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>

namespace yalta::robot {

// One rosbridge v2 connection (JSON over WebSocket): sends operations, hands each
// well-formed message received to onMessage, and reconnects with back-off when the
// connection drops (doubling from `initial` up to `max` seconds), so that the link above
// never waits on a dead socket. Event-driven: nothing here blocks.
class RosbridgeClient : public QObject {
    Q_OBJECT

public:
    RosbridgeClient(QUrl url, double initial, double max, QObject *parent = nullptr);
    ~RosbridgeClient() override;

    void open();
    // Closes for good: no reconnection afterwards.
    void close();
    bool isConnected() const { return m_connected; }
    const QUrl &url() const { return m_url; }
    // Sends one operation; false (and nothing sent) while the connection is down.
    bool send(const nlohmann::json &operation);

    std::function<void(const nlohmann::json &)> onMessage;
    // What came that is no rosbridge message (not JSON, no "op"), in words.
    std::function<void(const std::string &)> onMalformed;
    std::function<void()> onUp;
    std::function<void(const std::string &)> onDown;

private:
    void received(const QString &text);
    void dropped(const std::string &why);
    void retry();

    QUrl m_url;
    QWebSocket m_socket;
    QTimer m_retry;
    double m_initial;
    double m_max;
    double m_delay;
    bool m_connected = false;
    bool m_closing = false;
};

} // namespace yalta::robot
