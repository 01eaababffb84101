#include "monitor/robot_indicator.h"

#include "robot/robot_link.h"

namespace yalta::monitor {

RobotIndicator::RobotIndicator(robot::RobotLink &link, QWidget *parent)
    : QLabel(parent)
    , m_url(link.url().toString()) {
    setObjectName(QStringLiteral("robotIndicator"));
    setContentsMargins(8, 0, 8, 0);
    connect(&link, &robot::RobotLink::linkChanged, this, &RobotIndicator::show);
    show(link.isConnected());
}

void RobotIndicator::show(bool up) {
    m_wasUp = m_wasUp || up;
    // A word beside the colour: the state must not rest on colour alone.
    setText(up        ? tr("<span style='color:#2e7d32'>●</span> robot connected")
            : m_wasUp ? tr("<span style='color:#c62828'>●</span> robot link lost, reconnecting")
                      : tr("<span style='color:#9e9e9e'>●</span> robot: connecting"));
    setToolTip(m_url);
    setProperty("connected", up);
}

} // namespace yalta::monitor
