#include "robot/rosbridge_client.h"

#include <QAbstractSocket>
#include <algorithm>

namespace yalta::robot {

RosbridgeClient::RosbridgeClient(QUrl url, double initial, double max, QObject *parent)
    : QObject(parent)
    , m_url(std::move(url))
    , m_initial(initial)
    , m_max(std::max(max, initial))
    , m_delay(initial) {
    m_retry.setSingleShot(true);
    connect(&m_retry, &QTimer::timeout, this, &RosbridgeClient::retry);
    connect(&m_socket, &QWebSocket::connected, this, [this] {
        // Small messages both ways, each answered: without TCP_NODELAY, Nagle's algorithm
        // and the peer's delayed ACK hold a message back for 40 ms. QWebSocket keeps its
        // socket a child of its own, which is the one way to reach it.
        for (QAbstractSocket *tcp : m_socket.findChildren<QAbstractSocket *>())
            tcp->setSocketOption(QAbstractSocket::LowDelayOption, 1);
        m_connected = true;
        m_delay = m_initial; // the back-off starts over after each success
        if (onUp)
            onUp();
    });
    // Unconnected after an attempt that failed as after a drop: stateChanged says both
    // (disconnected does not follow a refused connection).
    connect(&m_socket, &QWebSocket::stateChanged, this, [this](QAbstractSocket::SocketState s) {
        if (s != QAbstractSocket::UnconnectedState)
            return;
        std::string why = m_socket.closeReason().toStdString();
        if (why.empty() && m_socket.error() != QAbstractSocket::UnknownSocketError)
            why = m_socket.errorString().toStdString();
        dropped(why.empty() ? "the connection closed" : why);
    });
    connect(&m_socket, &QWebSocket::textMessageReceived, this, &RosbridgeClient::received);
    connect(&m_socket, &QWebSocket::binaryMessageReceived, this, [this](const QByteArray &) {
        if (onMalformed)
            onMalformed("a binary message (CBOR is not asked for)");
    });
}

RosbridgeClient::~RosbridgeClient() {
    m_closing = true;
    m_socket.abort();
}

void RosbridgeClient::open() {
    m_closing = false;
    m_socket.open(m_url);
}

void RosbridgeClient::close() {
    m_closing = true;
    m_retry.stop();
    m_socket.close();
}

bool RosbridgeClient::send(const nlohmann::json &operation) {
    if (!m_connected)
        return false;
    m_socket.sendTextMessage(QString::fromStdString(operation.dump()));
    m_socket.flush(); // on the wire now, not at the event loop's next turn
    return true;
}

void RosbridgeClient::received(const QString &text) {
    nlohmann::json message = nlohmann::json::parse(text.toStdString(), nullptr, false);
    if (message.is_discarded() || !message.is_object() || !message.contains("op")
        || !message["op"].is_string()) {
        if (onMalformed)
            onMalformed(message.is_discarded() ? "not JSON" : "no \"op\"");
        return;
    }
    if (onMessage)
        onMessage(message);
}

void RosbridgeClient::dropped(const std::string &why) {
    bool wasUp = m_connected;
    m_connected = false;
    if (m_closing)
        return;
    if (wasUp && onDown)
        onDown(why);
    // A failed attempt comes here too (disconnected follows an error): try again later.
    m_retry.start(static_cast<int>(m_delay * 1000));
    m_delay = std::min(m_delay * 2, m_max);
}

void RosbridgeClient::retry() {
    if (!m_closing)
        m_socket.open(m_url);
}

} // namespace yalta::robot
