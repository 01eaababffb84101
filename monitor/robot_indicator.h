#pragma once

#include <QLabel>

namespace yalta::robot {
class RobotLink;
}

namespace yalta::monitor {

// The run tool bar's connection indicator when the run is on a robot: connected, or
// lost and reconnecting (the link's linkChanged).
class RobotIndicator : public QLabel {
    Q_OBJECT

public:
    explicit RobotIndicator(robot::RobotLink &link, QWidget *parent = nullptr);

private:
    void show(bool up);

    QString m_url;
    bool m_wasUp = false;
};

} // namespace yalta::monitor
